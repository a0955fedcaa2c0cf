#!/usr/bin/env bash
# Static check of docker/Dockerfile.gateway (no Docker engine on the CI machine):
#   * two stages from node:20-bookworm-slim: `build`, then the runtime stage;
#   * the build stage copies client/web's package.json and package-lock.json
#     before `npm ci`, runs `npm run build` (whose script runs protoc with the
#     local protoc-gen-es and vite) and `npm prune --omit=dev`;
#   * the runtime stage copies server.mjs, gateway/, gen/, dist/ and
#     node_modules from the build stage, runs as a numeric non-root USER,
#     EXPOSEs 8080 (the port deploy/gateway-deployment.yaml probes), has a
#     HEALTHCHECK of /healthz, and its ENTRYPOINT is the gateway on
#     0.0.0.0:8080 with --allow-insecure-remote;
#   * the context filter lets proto/ and client/web/ in, and keeps
#     node_modules, gen/ and dist/ out.
#   check_dockerfile_gateway.sh REPO_ROOT
set -euo pipefail
root=${1:?usage: check_dockerfile_gateway.sh REPO_ROOT}
file=$root/docker/Dockerfile.gateway
ignore=$root/docker/Dockerfile.gateway.dockerignore
fails=0 checks=0
expect() { # description, then a command that must succeed
  local what=$1; shift
  checks=$((checks + 1))
  if "$@" >/dev/null 2>&1; then echo "ok   $what"; else fails=$((fails + 1)); echo "FAIL $what"; fi
}
[ -f "$file" ] && [ -f "$ignore" ] || { echo "FAIL no $file or $ignore"; exit 1; }
logical=$(sed -e 's/^[[:space:]]*#.*$//' "$file" | awk '
  /\\[[:space:]]*$/ { sub(/\\[[:space:]]*$/, ""); buf = buf $0 " "; next }
  { buf = buf $0; if (buf ~ /[^[:space:]]/) print buf; buf = "" }')
build=$(awk '/^FROM[[:space:]]/ { n++ } n == 1' <<<"$logical")
runtime=$(awk '/^FROM[[:space:]]/ { n++ } n == 2' <<<"$logical")
expect "two stages" test "$(grep -c '^FROM' <<<"$logical")" -eq 2
expect "stage 1 is 'FROM node:20-bookworm-slim AS build'" grep -qE '^FROM[[:space:]]+node:20-bookworm-slim[[:space:]]+AS[[:space:]]+build' <<<"$build"
expect "stage 2 is FROM node:20-bookworm-slim" grep -qE '^FROM[[:space:]]+node:20-bookworm-slim' <<<"$runtime"
line() { grep -nE "$1" <<<"$build" | head -1 | cut -d: -f1; }
lock=$(line '^COPY[[:space:]].*client/web/package-lock\.json'); ci=$(line 'npm ci'); nb=$(line 'npm run build')
expect "the lock is COPYed before npm ci" test -n "$lock" -a -n "$ci" -a "${lock:-0}" -lt "${ci:-0}"
expect "npm run build after npm ci" test -n "$nb" -a "${ci:-0}" -lt "${nb:-0}"
expect "devDependencies pruned (npm prune --omit=dev)" grep -q 'npm prune --omit=dev' <<<"$build"
expect "Debian's protoc in the build stage" grep -q 'protobuf-compiler' <<<"$build"
expect "package.json's build script runs protoc with the local protoc-gen-es, then vite" \
  node -e 'const s = require(process.argv[1]).scripts; if (!/protoc .*node_modules\/\.bin\/protoc-gen-es/.test(s.gen) || !/npm run gen && vite build/.test(s.build)) process.exit(1)' "$root/client/web/package.json"
for p in server.mjs gateway gen dist node_modules; do
  expect "runtime has /app/$p from the build stage" grep -qE "^COPY[[:space:]]+--from=build[[:space:]]+/src/client/web/$p[[:space:]]+/app/$p" <<<"$runtime"
done
for m in $(grep -oE '"\./gateway/[a-z_]+\.mjs"' "$root/client/web/server.mjs" | tr -d '"'); do
  expect "server.mjs imports $m, which exists" test -f "$root/client/web/$m"
done
user=$(grep -E '^USER[[:space:]]' <<<"$runtime" | tail -1 | awk '{print $2}')
expect "runtime USER is numeric and not root ($user)" bash -c '[[ "$1" =~ ^[0-9]+(:[0-9]+)?$ ]] && [ "${1%%:*}" -ne 0 ]' _ "$user"
expect "EXPOSE 8080" grep -qE '^EXPOSE[[:space:]]+8080' <<<"$runtime"
expect "the Deployment's container port is 8080" grep -qE 'containerPort:[[:space:]]+8080' "$root/deploy/gateway-deployment.yaml"
expect "HEALTHCHECK of /healthz on 8080" grep -qE '^HEALTHCHECK.*127\.0\.0\.1:8080/healthz' <<<"$runtime"
expect "ENTRYPOINT is the gateway on 0.0.0.0:8080 with --allow-insecure-remote" \
  grep -qE '^ENTRYPOINT[[:space:]]+\["node", "/app/server\.mjs", "--listen", "0\.0\.0\.0:8080", "--allow-insecure-remote"\]' <<<"$runtime"
expect "the context filter starts from nothing (*)" grep -qxE '\*' "$ignore"
for p in proto client/web; do expect "$p/ reaches the context" grep -qxE "!$p/" "$ignore"; done
for p in node_modules gen dist; do expect "client/web/$p stays out" grep -qxE "client/web/$p" "$ignore"; done
echo "gateway dockerfile check: $checks checks, $fails failed"
echo "$((checks - fails)) passed, $fails failed"
[ "$fails" -eq 0 ]
