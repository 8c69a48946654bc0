#!/usr/bin/env bash
# Installs the Node tools the exchange tests run (tests/node/package-lock.json: the Khronos glTF
# Validator and a MaterialX WASM build) into tests/node/node_modules. Quick when already installed:
# `npm ci` runs only when the lock file differs from the one the last install recorded. Node.js and npm
# come from Debian when the machine has none. LOOKBENCH_SKIP_NPM=1 skips this step (the tests that need
# the tools then report SKIP with the reason).
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
dir="$root/tests/node"
if [ "${LOOKBENCH_SKIP_NPM:-0}" = 1 ]; then
  echo "install-npm-tools: skipped (LOOKBENCH_SKIP_NPM=1)"
  exit 0
fi
if ! command -v node >/dev/null 2>&1 || ! command -v npm >/dev/null 2>&1; then
  sudo=""
  [ "$(id -u)" -eq 0 ] || sudo="sudo"
  echo "install-npm-tools: installing Debian's nodejs and npm"
  $sudo apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends nodejs npm
fi
stamp="$dir/node_modules/.lookbench-installed-lock"
if [ -f "$stamp" ] && cmp -s "$stamp" "$dir/package-lock.json"; then
  echo "install-npm-tools: gltf-validator and @needle-tools/materialx present"
  exit 0
fi
echo "install-npm-tools: npm ci in tests/node"
(cd "$dir" && npm ci --no-audit --no-fund --loglevel=error)
cp "$dir/package-lock.json" "$stamp"
