#!/usr/bin/env bash
# The numerics checks on a GPU, in one call (issue: hard cases stay stable on both devices): the
# harness (fp32 and, where offered, fp16; the float controls the device offers), the guards that
# must survive the driver's compiler (the guide's mirror highlight must reach the read-back as a
# NaN; a particle born at an unsoftened point mass must leave the buffer finite), and every hard
# scene finite with fp16 shading.
#   bench/numerics_gpu.sh BIN_DIR ASSETS_DIR OUTDIR [TOOLS_DIR]
# VKT_TEST_PARTICLES: the folder of the test particle scenes (default ASSETS_DIR/test_particles).
# TOOLS_DIR holds pbr_reference and particle_reference (default BIN_DIR, as bench/pack_for_gpu.sh
# packs them; in a build tree they are in tests/).
set -uo pipefail
bin=${1:?folder of the programs}
assets=${2:?assets folder}
out=${3:?output directory}
tools=${4:-$bin}
mkdir -p "$out"
"$bin/numerics" --validation strict --albedo "$out/albedo.csv" --report "$out/numerics.md" --json "$out/numerics.json" \
  >"$out/numerics.txt" 2>&1
echo "numerics: $?"
grep -E "^(float controls|fp16|coverage|[0-9]+ inputs|  guide|the earlier grid|colour|integrators|directional|weak)" "$out/numerics.txt"
hard=$assets/scenes/hard
render() { # name, scene, flags...: renders at an odd size and checks the float read-back
  local name=$1 scene=$2
  shift 2
  "$bin/10_pbr" --headless --validation strict --size 321x181 --scene "$scene" --output-float "$out/$name.pfm" "$@" \
    >"$out/$name.log" 2>&1 || { echo "$name: render failed: $(tail -1 "$out/$name.log")"; return; }
  echo "$name: $("$tools/pbr_reference" --finite "$out/$name.pfm" 1e6 2>&1 | tail -1)"
}
render guide_mirror "$hard/mirror_highlight.json" --hdr-format rgba32f --brdf guide
for h in mirror_highlight sun_fp16 grazing light_on_surface normal_away degenerate; do
  render "fp16_$h" "$hard/$h.json" --shading-precision fp16
done
"$bin/11_compute_particles" --headless --validation strict --size 64x48 --frames 6 --particles 4096 \
  --scene "${VKT_TEST_PARTICLES:-$assets/test_particles}/nonfinite.json" --dump-particles "$out/nonfinite.json" >"$out/nonfinite.log" 2>&1
echo "particle born at a point mass: $? $("$tools/particle_reference" finite "$out/nonfinite.json" 2>&1 | tail -1)"
