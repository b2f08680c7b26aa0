#!/usr/bin/env bash
# Builds the libFuzzer targets with clang (AddressSanitizer and UBSan too) in build/fuzz and runs
# each for SECONDS (default 20) from its seed corpus in tests/fuzz/corpus/ (SPIR-V seeds are the
# project's compiled shaders). A crash, a sanitizer report, a leak of a foreign exception or a
# hang fails the script and leaves the input in build/fuzz/findings/.
#   scripts/fuzz.sh [SECONDS [TARGET...]]     e.g. scripts/fuzz.sh 600 scene gltf (default: every target)
# FUZZ_SUMMARY names the CSV the executions go to (default build/fuzz/fuzz_summary.csv).
set -euo pipefail
seconds=${1:-20}
shift || true
targets=("$@")
[ ${#targets[@]} -gt 0 ] || targets=(spirv image obj pipeline_cache scene gltf hdr particles printable tga mtl)
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=$root/build/fuzz
cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ \
  -DVKT_FUZZ=ON -DVKT_BUILD_TESTS=OFF \
  "-DCMAKE_CXX_FLAGS=-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined" \
  "-DCMAKE_EXE_LINKER_FLAGS=-fsanitize=address,undefined" >/dev/null
cmake --build "$build" --target fuzz_spirv fuzz_image fuzz_obj fuzz_pipeline_cache fuzz_scene fuzz_gltf fuzz_hdr fuzz_particles \
  fuzz_printable fuzz_tga fuzz_mtl spirv
mkdir -p "$build/findings"
summary=${FUZZ_SUMMARY:-$build/fuzz_summary.csv}
echo "target,seconds,executions,corpus_inputs" >"$summary"
# One target, from a fresh copy of its seeds: its summary row into fuzz_TARGET.row when it found
# nothing (a failure leaves no row, and its log and findings).
fuzz_one() {
  local target=$1 work=$build/corpus/$1 log=$build/fuzz_$1.log runs
  rm -rf "$work"; mkdir -p "$work"
  if [ "$target" = spirv ]; then cp "$build"/shaders/*.spv "$work/"; else cp "$root/tests/fuzz/corpus/$target"/* "$work/"; fi
  # detect_leaks=0: the loaders hold no memory across inputs, and stb/tinyobj's allocation
  # patterns are not the question; -timeout catches a hang, -rss_limit_mb a runaway allocation.
  ASAN_OPTIONS=detect_leaks=0 "$build/fuzz/fuzz_$target" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 \
    -artifact_prefix="$build/findings/$target-" "$work" >"$log" 2>&1 || return 0
  runs=$(grep -o 'Done [0-9]* runs' "$log" | tail -1 | awk '{print $2}')
  echo "$target,$seconds,${runs:-0},$(ls "$work" | wc -l)" >"$build/fuzz_$target.row"
}
# Each fuzzer is one process on one core: as many run at once as there are cores (FUZZ_JOBS),
# each still for SECONDS.
jobs=${FUZZ_JOBS:-$(nproc)}
for target in "${targets[@]}"; do
  rm -f "$build/fuzz_$target.row"
  while [ "$(jobs -rp | wc -l)" -ge "$jobs" ]; do wait -n || true; done
  fuzz_one "$target" &
done
wait
failed=0
for target in "${targets[@]}"; do
  if [ -f "$build/fuzz_$target.row" ]; then
    cat "$build/fuzz_$target.row" >>"$summary"
    echo "fuzz_$target: $(cut -d, -f3 "$build/fuzz_$target.row") executions in ${seconds} s, no problem found"
  else
    tail -40 "$build/fuzz_$target.log" || true
    echo "fuzz_$target found a problem: see $build/findings/ and $build/fuzz_$target.log"
    failed=1
  fi
done
exit $failed
