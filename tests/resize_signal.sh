#!/usr/bin/env bash
# resize_signal.sh PROGRAM SIZE TIMINGS [chapter flags...]: a windowed run resized over and over
# (xdotool), interrupted by SIGINT while it is resized. No frame begins and no swapchain recreation
# starts after the signal: the loop ends once the frames already submitted finish. The run's last
# line counts what came after the signal (run control notes each frame past the loop's last check
# and each recreation as it starts), and both counts must be 0. It used to recreate and render once
# more. TIMINGS is the run's --timings file (it must be written, as after any signal).
set -u
prog=$1 size=$2 timings=$3
shift 3
name=$(basename "$prog")
dir=$(mktemp -d)
pid=
rpid=
trap 'kill $rpid $pid 2>/dev/null; rm -rf "$dir"' EXIT
rm -f "$timings"
stdbuf -oL "$prog" --validation strict --size "$size" --frames 1000000 --timings "$timings" "$@" >"$dir/out" 2>"$dir/err" &
pid=$!
wid=$(timeout 60 xdotool search --sync --onlyvisible --name "^$name\$" | head -1)
[ -n "$wid" ] || { echo "FAIL: no window appeared"; exit 1; }
sleep 1
w=${size%x*} h=${size#*x}
(for i in $(seq 1 400); do xdotool windowsize "$wid" $((w - 40 + i % 7 * 20)) $((h - 40 + i % 5 * 20)) 2>/dev/null; sleep 0.03; done) &
rpid=$!
# The signal comes once the loop has recreated the swapchain for a resize (the set-up before the
# first frame can take seconds on a loaded machine), in the middle of the resizes.
for _ in $(seq 1 300); do grep -q "swapchain recreated" "$dir/out" && break; sleep 0.1; done
sleep 0.5
kill -INT "$pid"
wait "$pid"
rc=$?
kill "$rpid" 2>/dev/null; wait "$rpid" 2>/dev/null
cat "$dir/out"; cat "$dir/err" >&2
[ "$rc" -eq 130 ] || { echo "FAIL: exit code $rc, expected 130"; exit 1; }
grep -q "swapchain recreated" "$dir/out" || { echo "FAIL: the window was never resized"; exit 1; }
[ -s "$timings" ] || { echo "FAIL: no timings file after the signal"; exit 1; }
after=$(sed -n 's/.*stopped by signal 2 after a clean teardown; after the signal \([0-9]*\) frame(s) began and \([0-9]*\) swapchain recreation(s) ran$/\1 \2/p' "$dir/err")
[ -n "$after" ] || { echo "FAIL: no 'stopped by signal 2' line with its counts"; exit 1; }
[ "$after" = "0 0" ] || { echo "FAIL: after the signal, frames begun and recreations started: $after (expected 0 0)"; exit 1; }
echo "resize signal run ok"
