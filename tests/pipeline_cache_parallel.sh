#!/usr/bin/env bash
# pipeline_cache_parallel.sh PROGRAM DIR: four runs share one cache folder at once. Each saves
# through its own temporary and a rename, so none fails, none warns about a damaged cache, no
# temporary is left, and the cache they leave loads.
set -uo pipefail
prog=$1 dir=$2
rm -rf "$dir"; mkdir -p "$dir"
export XDG_CACHE_HOME=$dir
for round in 1 2 3; do
  pids=()
  for k in 1 2 3 4; do
    "$prog" --headless --validation strict --size 32x24 >"$dir/out$k.log" 2>"$dir/err$k.log" & pids+=($!)
  done
  for k in 1 2 3 4; do
    wait "${pids[$((k - 1))]}" || { echo "FAIL: run $k of round $round exited $?"; cat "$dir/err$k.log"; exit 1; }
    ! grep -q "ignored\|not saved\|\[validation" "$dir/err$k.log" || { echo "FAIL: run $k of round $round:"; cat "$dir/err$k.log"; exit 1; }
  done
done
left=$(ls "$dir/vulkan-chapters" | grep -v '^pipeline-[0-9a-f]*-[0-9a-f]*\.bin$')
[ -z "$left" ] || { echo "FAIL: temporaries left: $left"; exit 1; }
"$prog" --headless --validation strict --size 32x24 >"$dir/out.log" 2>"$dir/err.log" || exit 1
grep -q ": loaded" "$dir/out.log" || { echo "FAIL: the cache left behind does not load"; cat "$dir/err.log"; exit 1; }
echo "parallel cache ok"
