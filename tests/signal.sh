#!/usr/bin/env bash
# signal.sh SIGNAL EXPECTED_EXIT OUTPUT_FILE PROGRAM ARGS...
# Starts PROGRAM, waits until it has rendered for a while, sends SIGNAL, and checks that the run
# ended with EXPECTED_EXIT after a clean teardown and wrote OUTPUT_FILE (the last frame).
set -u
sig=$1 expected=$2 output=$3
shift 3
rm -f "$output"
"$@" > signal.out 2> signal.err &
pid=$!
# Wait for the first frames (the program prints its set-up line before the loop starts).
for _ in $(seq 1 100); do
  grep -q " on .*headless\| on .*fifo\| on .*mailbox\| on .*immediate" signal.out 2>/dev/null && break
  sleep 0.1
done
sleep 0.5
kill -s "$sig" "$pid"
wait "$pid"
rc=$?
cat signal.out
cat signal.err >&2
if [ "$rc" -ne "$expected" ]; then echo "FAIL: exit code $rc, expected $expected" >&2; exit 1; fi
if [ ! -s "$output" ]; then echo "FAIL: $output was not written" >&2; exit 1; fi
grep -q "stopped by signal" signal.err || { echo "FAIL: no 'stopped by signal' line" >&2; exit 1; }
echo "signal run ok"
