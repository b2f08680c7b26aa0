#!/usr/bin/env bash
# What measuring costs: chapter 06 headless at 800x600 with and without --timings (GPU timestamp
# queries written and read every frame), alternating ROUNDS times; wall time per frame from the
# difference of a long and a short run, as in frame_rate.sh.
#   [ROUNDS=5] bench/measuring_cost.sh BUILD_DIR OUTDIR
set -euo pipefail
build=${1:?build directory}
out=${2:?output directory}
rounds=${ROUNDS:-5}
mkdir -p "$out"
tmp=$(mktemp -d)
wall() { local TIMEFORMAT='%3R'; { time "$build/bin/06_pipeline" --validation off --headless --size 800x600 --frames "$1" "${@:2}" >/dev/null 2>&1; } 2>&1; }
echo "round,timings,ms_per_frame" >"$out/measuring_cost.csv"
for r in $(seq 1 "$rounds"); do
  for mode in off on; do
    extra=(); [ $mode = on ] && extra=(--timings "$tmp/t.json")
    a=$(wall 100 "${extra[@]}"); b=$(wall 5100 "${extra[@]}")
    echo "$r,$mode,$(awk -v a="$a" -v b="$b" 'BEGIN { printf "%.4f", 1000 * (b - a) / 5000 }')" >>"$out/measuring_cost.csv"
  done
done
rm -rf "$tmp"
awk -F, 'NR > 1 { v[$2] = v[$2] " " $3 } END { for (m in v) print "timings " m ":" v[m] " ms/frame" }' "$out/measuring_cost.csv"
