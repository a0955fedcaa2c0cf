#!/usr/bin/env bash
# Installs every Debian 12 package Bicameral needs to build, test and run.
# Idempotent: used by the README, by .ci/run and by docker/Dockerfile.
#   scripts/install-deps.sh           build + test dependencies
#   scripts/install-deps.sh --runtime only what the server binary needs at run time
#   scripts/install-deps.sh --bench   also python3-gmsh (the peer our benchmarks compare against,
#                                     driven from Python; the gmsh CLI is a test dependency)
# Where Node.js is installed (not in the server image's build stage), the
# build list also brings the browser page's packages: Debian's chromium for
# its tests, and client/web's npm packages with `npm ci` from its
# package-lock.json (the project's one npm install; the build downloads nothing).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)

mode=build
for arg in "$@"; do
  case "$arg" in
    --runtime) mode=runtime ;;
    --bench) mode=bench ;;
    *) echo "install-deps.sh: unknown option $arg" >&2; exit 2 ;;
  esac
done

if [ "$(id -u)" -ne 0 ]; then SUDO=sudo; else SUDO=; fi
export DEBIAN_FRONTEND=noninteractive
APT="$SUDO apt-get -o DPkg::Lock::Timeout=600 -y --no-install-recommends"

# Runtime (docker/Dockerfile): the packages of every shared library the server
# loads (ldd + dpkg -S; tests/deploy checks it). OpenMesh: the server reads
# surface files sent as bytes (Surface.file) with the CLI's readers.
runtime_pkgs=(
  libgrpc++1.51 libgrpc29 libprotobuf32 libabsl20220623 libspdlog1.10 libfmt9 libtbb12 libopenmesh1
  ca-certificates
)
build_pkgs=(
  build-essential cmake ninja-build pkg-config git
  libgrpc++-dev protobuf-compiler-grpc libprotobuf-dev protobuf-compiler libabsl-dev
  libspdlog-dev libopenmesh-dev libeigen3-dev libcli11-dev nlohmann-json3-dev libtbb-dev libcairo2-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  grpc-proto python3-grpcio python3-protobuf openssl
  yamllint clang libclang-rt-14-dev
  # The Python package (client/python) and its tests: pip install into a venv
  # over Debian's Python, numpy and meshio; output files read back by Gmsh
  # 4.8 (the CLI only, never linked) and solved by CalculiX.
  python3-numpy python3-meshio python3-pytest python3-venv python3-pip python3-setuptools python3-wheel
  gmsh calculix-ccx
)
bench_pkgs=(python3-gmsh)
web_pkgs=(chromium)
has_node=0
if command -v node >/dev/null && command -v npm >/dev/null; then has_node=1; fi

case "$mode" in
  runtime) pkgs=("${runtime_pkgs[@]}") ;;
  build) pkgs=("${build_pkgs[@]}") ;;
  bench) pkgs=("${build_pkgs[@]}" "${bench_pkgs[@]}") ;;
esac
if [ "$mode" != runtime ] && [ "$has_node" = 1 ]; then pkgs+=("${web_pkgs[@]}"); fi

# client/web's npm packages, again only when package-lock.json changed.
install_web() {
  [ "$mode" != runtime ] && [ -f "$root/client/web/package-lock.json" ] || return 0
  if [ "$has_node" = 0 ]; then
    echo "install-deps: no node/npm: the browser page (client/web) is not built (cmake turns BICAMERAL_WEB off)"
    return 0
  fi
  local web=$root/client/web
  if ! node -e 'const [a, b] = process.versions.node.split(".").map(Number); process.exit(a > 20 || (a === 20 && b >= 19) ? 0 : 1)'; then
    echo "install-deps: client/web needs Node.js >= 20.19 (found $(node --version))" >&2
    exit 1
  fi
  if [ -d "$web/node_modules" ] && [ -f "$web/node_modules/.bicameral-lock" ] &&
     cmp -s "$web/package-lock.json" "$web/node_modules/.bicameral-lock"; then
    echo "install-deps: client/web npm packages present"
    return 0
  fi
  echo "install-deps: npm ci in client/web"
  (cd "$web" && timeout 600 npm ci --no-audit --no-fund --prefer-offline --loglevel=error)
  cp "$web/package-lock.json" "$web/node_modules/.bicameral-lock"
}

missing=()
for p in "${pkgs[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#pkgs[@]} packages present"
else
  echo "install-deps: installing ${missing[*]}"
  $SUDO apt-get -o DPkg::Lock::Timeout=600 update -qq
  $APT install "${missing[@]}"
fi
install_web
