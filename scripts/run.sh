#!/usr/bin/env bash
# The main job: installs what is missing, builds, and runs the most advanced chapter. Without a
# display it renders headless (90 frames, three seconds of particles); either way it writes the
# image it names (default: out/main.png; a window shows 600 frames, about ten seconds with fifo,
# unless --frames says otherwise).
#   scripts/run.sh [chapter flags...]
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
"$root/scripts/setup.sh" release
cd "$root"
main=11_compute_particles # the full renderer: chapter 10's scene with compute particles
if [ -z "${XDG_RUNTIME_DIR:-}" ]; then
  export XDG_RUNTIME_DIR="$root/build/xdg-runtime"
  mkdir -p -m 700 "$XDG_RUNTIME_DIR"
fi
mkdir -p "$root/out"
args=("$@")
printf '%s\n' "${args[@]}" | grep -qE -- '^--output(=|$)' || args+=(--output "$root/out/main.png")
if ! printf '%s\n' "${args[@]}" | grep -qE -- '^--frames(=|$)'; then
  if [ -n "${DISPLAY:-}${WAYLAND_DISPLAY:-}" ]; then
    args+=(--frames 600)
  else # headless: three seconds of simulation in fixed steps, so that the fountains are running
    args+=(--frames 90)
    printf '%s\n' "${args[@]}" | grep -qE -- '^--dt(=|$)' || args+=(--dt 0.033)
  fi
fi
exec "$root/build/release/bin/$main" "${args[@]}"
