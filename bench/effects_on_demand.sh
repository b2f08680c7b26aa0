#!/usr/bin/env bash
# Effects on demand, measured: each benchmark scene rendered with its specialized pipelines and
# with --uber, at 1920x1080, GPU timestamps over FRAMES frames after WARMUP, plus the variant count,
# the pipeline build time and the fragment shaders' instruction counts.
#   bench/effects_on_demand.sh BIN_DIR ASSETS_DIR OUTDIR    (then bench/plot_effects.py OUTDIR/effects.csv)
# VKT_EFFECTS_FRAMES (default 100) and VKT_EFFECTS_WARMUP (default 20) change the counts.
set -uo pipefail
bin=${1:?folder of 10_pbr}
assets=${2:?the assets folder of the build}
out=${3:?output directory}
frames=${VKT_EFFECTS_FRAMES:-100}
warmup=${VKT_EFFECTS_WARMUP:-20}
mkdir -p "$out/json"
csv=$out/effects.csv
echo "scene,mode,device,driver,variants,pipelines,build_ms,pbr_median_ms,pbr_p5_ms,pbr_p95_ms,samples,fragment_instructions" >"$csv"
for scene in environment_only one_directional eight_points textured foliage; do
  file=$assets/scenes/effects/$scene.json
  plan=$("$bin/10_pbr" --scene "$file" --print-plan)
  echo "$plan" >"$out/$scene.plan.txt"
  for mode in specialized uber; do
    flag=(); [ $mode = uber ] && flag=(--uber)
    log=$("$bin/10_pbr" --validation strict --headless --size 1920x1080 --frames $((frames + warmup)) --warmup "$warmup" \
          --dt 0.01 --scene "$file" "${flag[@]}" --timings "$out/json/$scene-$mode.json" 2>&1) || { echo "$scene $mode failed: $log"; continue; }
    built=$(echo "$log" | grep -oE "[0-9]+ pipeline\(s\) built for [0-9]+ variant\(s\)[^0-9]*[0-9.]+ ms")
    pipelines=$(echo "$built" | awk '{print $1}')
    variants=$(echo "$built" | awk '{print $5}')
    build_ms=$(echo "$built" | awk '{print $(NF-1)}')
    if [ $mode = uber ]; then
      instructions=$(echo "$plan" | grep -oE "uber shader: [0-9]+" | awk '{print $3}')
    else # the draws' variants, as a list
      instructions=$(echo "$plan" | grep -oE "fragment shader [0-9]+" | awk '{print $3}' | paste -sd/ -)
    fi
    python3 - "$out/json/$scene-$mode.json" "$scene" "$mode" "$variants" "$pipelines" "$build_ms" "$instructions" >>"$csv" <<'PY'
import json, sys
j = json.load(open(sys.argv[1])); p = j["gpu_ms"]["pbr pass"]
scene, mode, variants, pipelines, build, instr = sys.argv[2:8]
print(f'{scene},{mode},"{j["device"]}","{j["driver"]}",{variants},{pipelines},{build},{p["median"]:.4f},{p["p5"]:.4f},{p["p95"]:.4f},{p["samples"]},{instr}')
PY
    echo "$scene $mode done"
  done
done
echo "wrote $csv"
