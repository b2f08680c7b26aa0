#!/usr/bin/env bash
# Renders the pictures of docs/src/11_compute_particles.md into docs/images/ with a built chapter 11:
#   scripts/doc_images_11.sh [BUILD_DIR]   (default build/ci)
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-$root/build/ci}
ch=$build/bin/11_compute_particles
out=$root/docs/images
r() { "$ch" --headless --validation strict "$@" >/dev/null; }
# The default scene after three seconds: both fountains running, the far one behind the spheres.
r --size 960x540 --frames 90 --dt 0.033 --output "$out/11_compute_particles.png"
# The occlusion test's scene: in front of the sphere, behind it (hidden), beside it.
r --size 320x320 --frames 4 --dt 0.05 --scene "$root/tests/data/particles/occlusion.json" --output "$out/11_occlusion.png"
# The README's picture: the same scene with the overlay (chapter 10's overlay.hpp) shown. Its times
# are this run's, on the machine that made it: a picture of the overlay, not a measurement.
r --size 960x540 --frames 90 --dt 0.033 --overlay on --output "$out/11_overlay.png"
