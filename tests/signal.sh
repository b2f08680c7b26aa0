#!/usr/bin/env bash
# signal.sh SIGNAL EXPECTED_EXIT OUTPUT_FILE PROGRAM ARGS...
# Starts PROGRAM, waits until it has rendered for a while, sends SIGNAL, and checks that the run
# ended with EXPECTED_EXIT after a clean teardown and wrote OUTPUT_FILE (the last frame).
set -u
sig=$1 expected=$2 output=$3
shift 3
rm -f "$output"
# Its own files: signal tests of several chapters run at once in the same folder.
log=$(mktemp -d)
trap 'rm -rf "$log"' EXIT
"$@" > "$log/out" 2> "$log/err" &
pid=$!
# Wait for the first frames (the program prints its set-up line before the loop starts).
for _ in $(seq 1 100); do
  grep -q " on .*headless\| on .*fifo\| on .*mailbox\| on .*immediate" "$log/out" 2>/dev/null && break
  sleep 0.1
done
sleep 0.5
kill -s "$sig" "$pid"
wait "$pid"
rc=$?
cat "$log/out"
cat "$log/err" >&2
if [ "$rc" -ne "$expected" ]; then echo "FAIL: exit code $rc, expected $expected" >&2; exit 1; fi
if [ ! -s "$output" ]; then echo "FAIL: $output was not written" >&2; exit 1; fi
grep -q "stopped by signal" "$log/err" || { echo "FAIL: no 'stopped by signal' line" >&2; exit 1; }
echo "signal run ok"
