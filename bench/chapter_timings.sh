#!/usr/bin/env bash
# Runs every rendering chapter headless at 1920x1080 for 300 frames under strict validation and
# collects their --timings JSON, plus chapter 09's depth-precision sweep, into OUTDIR:
#   bench/chapter_timings.sh BUILD_DIR OUTDIR
# Each run names its device in its JSON. Compare numbers only within one run of this script.
set -euo pipefail
build=${1:?build directory, e.g. build/release}
out=${2:?output directory}
mkdir -p "$out/json"
bin=$build/bin
H=(--validation strict --headless --size 1920x1080 --frames 300 --dt 0.01)
t() { local name=$1; shift; "$bin/$1" "${@:2}" --timings "$out/json/$name.json" >/dev/null || return 1; echo "$name done"; }
t 03_clear 03_swapchain "${H[@]}"
t 04_render_pass 04_render_pass "${H[@]}"
t 06_triangle 06_pipeline "${H[@]}"
t 06_triangle_novalidation 06_pipeline --validation off --headless --size 1920x1080 --frames 300
t 07_cube 07_buffers "${H[@]}"
t 08_nomips_aniso1 08_textures "${H[@]}" --no-mipmaps --anisotropy 1
t 08_mips_aniso1 08_textures "${H[@]}" --anisotropy 1
t 08_mips_aniso16 08_textures "${H[@]}" --anisotropy 16
t 09_torus_standard 09_depth "${H[@]}"
t 09_torus_reversez 09_depth "${H[@]}" --reverse-z --infinite-far
"$bin/depth_sweep" --validation strict --csv "$out/depth_sweep.csv" >/dev/null
for f in "$out"/json/*.json; do echo "== $(basename "$f" .json)"; cat "$f"; done >"$out/timings.txt"
echo "wrote $out/timings.txt and $out/depth_sweep.csv"
