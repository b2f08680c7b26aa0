#!/usr/bin/env bash
# The main job: installs what is missing, builds, and runs the most advanced chapter. Without a
# display it renders headless; either way it writes the image it names (default: out/main.png;
# a window shows 600 frames, about ten seconds with fifo, unless --frames says otherwise).
#   scripts/run.sh [chapter flags...]
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
"$root/scripts/setup.sh" release
cd "$root"
main=10_pbr # the most advanced chapter so far
if [ -z "${XDG_RUNTIME_DIR:-}" ]; then
  export XDG_RUNTIME_DIR="$root/build/xdg-runtime"
  mkdir -p -m 700 "$XDG_RUNTIME_DIR"
fi
mkdir -p "$root/out"
args=("$@")
printf '%s\n' "${args[@]}" | grep -qE -- '^--output(=|$)' || args+=(--output "$root/out/main.png")
printf '%s\n' "${args[@]}" | grep -qE -- '^--frames(=|$)' || [ -z "${DISPLAY:-}${WAYLAND_DISPLAY:-}" ] || args+=(--frames 600)
exec "$root/build/release/bin/$main" "${args[@]}"
