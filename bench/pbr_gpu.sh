#!/usr/bin/env bash
# Chapter 10 on a device, in one call: GPU time per pass of the default scene and its variants at
# 1920x1080, the double-precision reference, the white furnace and the hard-case scenes.
#   bench/pbr_gpu.sh BIN_DIR ASSETS_DIR OUTDIR   (BIN_DIR holds 10_pbr and pbr_reference, or
#   VKT_PBR_REFERENCE names the reference; VKT_PBR_FRAMES the frames per timing, default 300)
# Run by bench/gpu_run.sh on the GPU machine, and by hand on lavapipe.
set -uo pipefail
bin=${1:?folder of 10_pbr and pbr_reference}
assets=${2:?the assets folder of the build}
out=${3:?output directory}
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
frames=${VKT_PBR_FRAMES:-300}
ref=${VKT_PBR_REFERENCE:-$bin/pbr_reference}
mkdir -p "$out/json" "$out/images"
H=(--validation strict --headless --size 1920x1080 --frames "$frames" --dt 0.01)
t() { local name=$1; shift; "$bin/10_pbr" "${H[@]}" "$@" --timings "$out/json/$name.json" >"$out/$name.log" 2>&1; echo "$name: $?"; }
t default
t default_rgba32f --hdr-format rgba32f
t default_msaa4 --msaa 4
t environment --scene "$assets/scenes/environment.json"
# The checks: the reference at 480x270 in both HDR formats, the furnace, each hard case.
c() { "$bin/10_pbr" --validation strict --headless "$@" >>"$out/checks.log" 2>&1 || echo "render failed: $*" >>"$out/checks.log"; }
for f in rgba32f rgba16f; do
  tol=1e-3; [ $f = rgba16f ] && tol=2e-3
  c --size 480x270 --hdr-format $f --output "$out/images/reference_$f.png" --output-float "$out/images/reference_$f.pfm"
  echo "== reference $f" >>"$out/checks.log"
  "$ref" "$assets/scenes/default.json" "$out/images/reference_$f.pfm" --tolerance $tol >>"$out/checks.log" 2>&1
  echo "reference $f: $?"
done
c --size 480x160 --hdr-format rgba32f --scene "$root/tests/data/scenes/furnace.json" --output-float "$out/images/furnace.pfm"
echo "== furnace" >>"$out/checks.log"
"$ref" "$root/tests/data/scenes/furnace.json" "$out/images/furnace.pfm" --furnace 1 >>"$out/checks.log" 2>&1
echo "furnace: $?"
echo "scene,format,brdf,finite_check" >"$out/hard_cases.csv"
for sc in grazing light_on_surface mirror_highlight sun_fp16 normal_away degenerate; do
  for f in rgba16f rgba32f; do
    for b in ours guide; do
      bound=65504; [ $f = rgba32f ] && bound=1e5; [ $sc = sun_fp16 ] && [ $f = rgba32f ] && bound=1e10
      c --size 321x181 --hdr-format $f --brdf $b --scene "$assets/scenes/hard/$sc.json" --output-float "$out/images/hard.pfm"
      echo "== $sc $f $b" >>"$out/checks.log"
      line=$("$ref" --finite "$out/images/hard.pfm" $bound 2>&1 | head -1)
      echo "$line" >>"$out/checks.log"
      echo "$sc,$f,$b,\"$line\"" >>"$out/hard_cases.csv"
    done
  done
done
rm -f "$out/images/hard.pfm"
echo "pbr_gpu done"
