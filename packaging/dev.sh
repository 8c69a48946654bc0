#!/usr/bin/env bash
# One entry point for a developer or CI on Debian 12:
#   packaging/dev.sh run   install what is missing, build (Release), open the editor on the default scene
#   packaging/dev.sh test  install what is missing, build, run the whole test suite headless (ctest)
#   packaging/dev.sh package  install what is missing, build, write $BUILD_DIR/lookbench_<version>_<arch>.deb
# Environment: BUILD_DIR (default build), BUILD_TYPE (default Release), JOBS (default nproc).
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
mode=${1:-}
case "$mode" in run|test|build|package) ;; *) echo "usage: packaging/dev.sh run|test|build|package" >&2; exit 2;; esac
shift || true
bash "$root/packaging/install-deps.sh"
build=${BUILD_DIR:-$root/build}
jobs=${JOBS:-$(nproc)}
cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE="${BUILD_TYPE:-Release}" ${CMAKE_ARGS:-}
cmake --build "$build" -j "$jobs"
case "$mode" in
  run)   exec "$build/app/lookbench" "$@" ;;
  test)  cd "$build" && ctest --output-on-failure -j "$jobs" "$@" ;;
  build) ;;
  # Runs in the build folder so the .deb lands there; CPack's preinstall step finds everything built.
  package) cd "$build" && cpack -G DEB "$@" ;;
esac
