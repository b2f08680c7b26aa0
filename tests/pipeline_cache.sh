#!/usr/bin/env bash
# pipeline_cache.sh PROGRAM DIR: the cache file is created, reused, and a corrupt or foreign one is
# ignored with a warning (exit 0, no validation message).
set -euo pipefail
prog=$1 dir=$2
rm -rf "$dir"; mkdir -p "$dir"
export XDG_CACHE_HOME=$dir
run() { "$prog" --headless --validation strict --size 64x64 >"$dir/out.log" 2>"$dir/err.log" || { cat "$dir/out.log" "$dir/err.log"; exit 1; }
        ! grep -q '\[validation' "$dir/err.log" || { cat "$dir/err.log"; exit 1; }; }
run; grep -q ': new' "$dir/out.log" || { echo "first run should create the cache"; exit 1; }
file=$(ls "$dir"/vulkan-chapters/pipeline-*.bin)
run; grep -q ': loaded' "$dir/out.log" || { echo "second run should load the cache"; exit 1; }
printf 'garbage' >"$file"
run; grep -q 'ignored: shorter than its header' "$dir/err.log" || { cat "$dir/err.log"; echo "corrupt cache not reported"; exit 1; }
# A foreign cache: a valid header with another vendor ID.
python3 - "$file" <<'PY' 2>/dev/null || printf '\x20\x00\x00\x00\x01\x00\x00\x00\xde\x10\x00\x00\x00\x00\x00\x00AAAAAAAAAAAAAAAA' >"$file"
import struct, sys
open(sys.argv[1], "wb").write(struct.pack("<IIII", 32, 1, 0x10DE, 0x1234) + b"A" * 16)
PY
run; grep -q 'ignored: made for another device' "$dir/err.log" || { cat "$dir/err.log"; echo "foreign cache not reported"; exit 1; }
echo "pipeline cache ok"
