#!/usr/bin/env bash
# The main job: installs what is missing, builds, and runs the most advanced chapter. Without a
# display it renders headless; either way it writes the image it names (default: out/main.png).
#   scripts/run.sh [chapter flags...]
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
"$root/scripts/setup.sh" release
cd "$root"
main=02_device # the most advanced chapter so far
if [ -z "${XDG_RUNTIME_DIR:-}" ]; then
  export XDG_RUNTIME_DIR="$root/build/xdg-runtime"
  mkdir -p -m 700 "$XDG_RUNTIME_DIR"
fi
exec "$root/build/release/bin/$main" "$@"
