#!/usr/bin/env bash
# Takes the editor's screenshots in docs/images/: editor.png (the overview the README opens with),
# hdri-browser.png, compare-ab.png and pixel-probe.png. build/tests/editor_screenshots drives the real
# main window on a virtual 1920 x 1080 screen (Xvfb) in a fresh profile: a built-in preset on a torus
# model, the HDRI browser, an A/B comparison (the preset on studio against gold on sunset) and the
# pixel probe; each PNG is kept under 400 KB (scaled down when needed).
# Needs the Debian package xvfb (xvfb-run) and the tool built:
#   cmake --build build --target editor_screenshots
# Usage: docs/tools/take-screenshots.sh [BUILD_DIR] [PRESET_ID]
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
build=${1:-$root/build}
preset=${2:-car_paint}
tool=$build/tests/editor_screenshots
if [[ ! -x $tool ]]; then
    echo "take-screenshots: $tool not found; build it: cmake --build $build --target editor_screenshots" >&2
    exit 1
fi
profile=$(mktemp -d)
trap 'rm -rf "$profile"' EXIT
mkdir -p "$root/docs/images" && mkdir -m 700 "$profile/run"
HOME=$profile XDG_CONFIG_HOME=$profile/config XDG_CACHE_HOME=$profile/cache XDG_DATA_HOME=$profile/data \
XDG_RUNTIME_DIR=$profile/run QT_QPA_PLATFORM=xcb \
    xvfb-run -a -s "-screen 0 1920x1080x24" "$tool" "$root/docs/images" "$preset"
