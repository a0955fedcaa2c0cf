#!/usr/bin/env bash
# The main job: start bicameral-server on a free loopback port, mesh every
# sample part through the CLI client, write meshes and reports to out/; start
# the browser gateway, print the page's URL and take screenshots of the page
# (out/web_*.png); stop both. Usage: scripts/main-job.sh BUILD_DIR
set -euo pipefail
build=${1:-build/release}
root=$(cd "$(dirname "$0")/.." && pwd)
out="$root/out"
mkdir -p "$out"

log="$out/server.log"
"$build/server/bicameral-server" --listen 127.0.0.1:0 >"$out/server.port" 2>"$log" &
server_pid=$!
gateway_pid=
stop_all() {
  for pid in $gateway_pid $server_pid; do kill "$pid" 2>/dev/null || true; wait "$pid" 2>/dev/null || true; done
}
trap stop_all EXIT
for _ in $(seq 100); do
  grep -q '^PORT ' "$out/server.port" 2>/dev/null && break
  kill -0 "$server_pid" 2>/dev/null || { echo "main-job: the server did not start:" >&2; cat "$log" >&2; exit 1; }
  sleep 0.1
done
port=$(awk '/^PORT /{print $2}' "$out/server.port")
[ -n "$port" ] || { echo "main-job: the server printed no port" >&2; exit 1; }
echo "bicameral-server listening on 127.0.0.1:$port (log: $log)"

# part  global size
cases=(
  "plate 4"
  "plate_hole 3"
  "l_bracket 2.5"
  "box 2"
)
for c in "${cases[@]}"; do
  set -- $c
  part=$1 size=$2
  "$build/client/cli/bicameral" mesh "$root/tests/data/$part.msh" --server "127.0.0.1:$port" \
    --global-size "$size" --element tri \
    -o "$out/$part.msh" --vtk "$out/$part.vtk" --vtu "$out/$part.vtu" --inp "$out/$part.inp" \
    --bdf "$out/$part.bdf" --report "$out/$part.report.json" --request-id "main-$part"
done
# Local chambers: cases of tests/data/README.md, each with a picture.
#   name  element  global size  controls
chambers=(
  "plate_fig19 tri 8 vertex@100,0,0:size=0.5,radius=5"
  "plate_colliding quad 8 face@40,50,0:size=0.5,radius=5 face@52,50,0:size=0.5,radius=5"
  "plate_fibonacci quad 8 face@50,50,0:size=0.5,radius=10,layers=fibonacci:6"
)
for c in "${chambers[@]}"; do
  set -- $c
  name=$1 element=$2 size=$3
  shift 3
  locals=()
  for spec in "$@"; do locals+=(--local "$spec"); done
  "$build/client/cli/bicameral" mesh "$root/tests/data/plate.msh" --server "127.0.0.1:$port" \
    --global-size "$size" --element "$element" "${locals[@]}" \
    -o "$out/$name.msh" --report "$out/$name.report.json" --png "$out/$name.png" --view 0,0,1 \
    --request-id "main-$name"
done
# The paper's Figs. 19 and 20 (s_g 8, s_l 0.5, R 5 at a corner) on the flat and on the curved plate: the
# corner chamber's picture and the size along the diagonal (on the curved plate along the surface).
"$build/client/cli/bicameral" mesh "$root/tests/data/curved_plate.msh" --server "127.0.0.1:$port" \
  --global-size 8 --element tri --local vertex@50,0,0:size=0.5,radius=5 \
  -o "$out/curved_plate_fig19.msh" --report "$out/curved_plate_fig19.report.json" \
  --png "$out/curved_plate_fig19.png" --view 1,0.3,0.4 --request-id main-curved_plate_fig19
"$build/client/cli/bicameral" plot-size "$root/tests/data/plate.msh" --line 100,0,0:0,100,0 \
  --global-size 8 --local vertex@100,0,0:size=0.5,radius=5 \
  --svg "$out/plate_fig20.svg" --json "$out/plate_fig20.json"
"$build/client/cli/bicameral" plot-size "$root/tests/data/curved_plate.msh" --line 50,0,0:0,50,60 --on-surface \
  --global-size 8 --local vertex@50,0,0:size=0.5,radius=5 \
  --svg "$out/curved_plate_fig20.svg" --json "$out/curved_plate_fig20.json"
echo "meshes (MSH 4.1, VTK, VTU), solver input (Abaqus/CalculiX .inp, Nastran .bdf), reports (JSON), chamber"
echo "pictures (PNG) and the Fig. 20 size plots (SVG) are in $out"

# The browser page: the gateway on a free loopback port, forwarding to the server.
if [ ! -f "$root/client/web/dist/index.html" ] || ! command -v node >/dev/null; then
  echo "main-job: the browser page is not built (needs node and scripts/install-deps.sh); no gateway" >&2
  exit 0
fi
node "$root/client/web/server.mjs" --listen 127.0.0.1:0 --upstream "127.0.0.1:$port" \
  >"$out/gateway.port" 2>"$out/gateway.log" &
gateway_pid=$!
for _ in $(seq 100); do
  grep -q '^PORT ' "$out/gateway.port" 2>/dev/null && break
  kill -0 "$gateway_pid" 2>/dev/null || { echo "main-job: the gateway did not start:" >&2; cat "$out/gateway.log" >&2; exit 1; }
  sleep 0.1
done
gport=$(awk '/^PORT /{print $2}' "$out/gateway.port")
[ -n "$gport" ] || { echo "main-job: the gateway printed no port" >&2; exit 1; }
echo "the page: http://127.0.0.1:$gport/ (gateway log: $out/gateway.log)"
echo "page screenshots (box.msh: part, controls, streamed mesh):"
node "$root/client/web/scripts/screenshots.mjs" "http://127.0.0.1:$gport/" "$out" | sed 's/^/  /'
