#!/usr/bin/env bash
# Takes docs/images/editor.png: the editor on its default scene, in a fresh profile, on a virtual
# 1600x1000 screen (Xvfb). Needs the Debian packages xvfb, x11-apps (xwd), netpbm and xdotool.
# Usage: docs/tools/screenshot-editor.sh [LOOKBENCH_BINARY] [OUT.png]
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
binary=${1:-$root/build/app/lookbench}
out=${2:-$root/docs/images/editor.png}
profile=$(mktemp -d)
export HOME=$profile XDG_CONFIG_HOME=$profile/config XDG_DATA_HOME=$profile/data QT_QPA_PLATFORM=xcb
display=:$((90 + RANDOM % 9))
Xvfb "$display" -screen 0 1600x1000x24 -nolisten tcp &
xvfb=$!
trap 'kill "$app" "$xvfb" 2>/dev/null || true; rm -rf "$profile"' EXIT
export DISPLAY=$display
sleep 1
"$binary" &
app=$!
window=$(timeout 60 xdotool search --sync --onlyvisible --class lookbench | head -n 1)
xdotool windowmove "$window" 0 0 windowsize "$window" 1600 1000
sleep "${SETTLE_SECONDS:-12}" # the first HDRI bake and frame, on a software GPU
mkdir -p "$(dirname "$out")"
xwd -root -silent | xwdtopnm 2>/dev/null | pnmtopng > "$out.tmp" && mv "$out.tmp" "$out"
echo "wrote $out"
