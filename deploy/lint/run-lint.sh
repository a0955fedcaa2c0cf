#!/usr/bin/env bash
# Lints deploy/*.yaml: yamllint (syntax, style), then lint.js (Kubernetes 1.27
# schemas from the npm package kubernetes-models, field names through its
# TypeScript interfaces, the project's rules, and a self-test that each check
# still fires). ctest runs it as deploy_manifests_lint.
#   deploy/lint/run-lint.sh [WORKDIR]
# The npm packages are installed with `npm ci` from package-lock.json into
# WORKDIR (default build/deploy-lint), once, and again when the lock changes;
# the source tree gets no node_modules.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
deploy=$(dirname "$here")
workdir=${1:-$(dirname "$deploy")/build/deploy-lint}

for tool in yamllint node npm; do
  if ! command -v "$tool" >/dev/null; then
    echo "deploy lint: $tool is missing (yamllint: scripts/install-deps.sh; node/npm: the machine's Node.js)" >&2
    exit 1
  fi
done

echo "yamllint $(yamllint --version | awk '{print $2}'): $deploy/*.yaml"
yamllint --strict -c "$here/yamllint.yaml" "$deploy"/*.yaml

mkdir -p "$workdir"
if [ ! -d "$workdir/node_modules" ] || ! cmp -s "$here/package-lock.json" "$workdir/package-lock.json"; then
  echo "npm ci in $workdir"
  rm -rf "$workdir/node_modules"
  cp "$here/package.json" "$here/package-lock.json" "$workdir/"
  (cd "$workdir" && timeout 300 npm ci --no-audit --no-fund --prefer-offline --loglevel=error)
fi
cp "$here/lint.js" "$workdir/lint.js"
timeout 120 node "$workdir/lint.js" "$deploy" --self-test
