#!/usr/bin/env bash
# resize_signal.sh PROGRAM SIZE TIMINGS [chapter flags...]: a windowed run resized over and over
# (xdotool), interrupted by SIGINT while it is resized. No frame begins and no swapchain is
# recreated after the signal, so the loop ends once the frames already submitted finish: its
# "frames rendered" line comes within one and a half of its median frame time (TIMINGS, its
# --timings file; a recreation is part of the frame it happens in), the teardown after it not
# counted. It used to recreate and render once more, ending two to three frames later.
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
sleep 1.5
start=$(date +%s%N)
kill -INT "$pid"
# The end of the loop: the line printed once the GPU is idle and the outputs are written.
for _ in $(seq 1 2000); do grep -q "^frames rendered:" "$dir/out" && break; sleep 0.005; done
end=$(date +%s%N)
wait "$pid"
rc=$?
kill "$rpid" 2>/dev/null; wait "$rpid" 2>/dev/null
cat "$dir/out"; cat "$dir/err" >&2
[ "$rc" -eq 130 ] || { echo "FAIL: exit code $rc, expected 130"; exit 1; }
grep -q "stopped by signal 2" "$dir/err" || { echo "FAIL: no 'stopped by signal' line"; exit 1; }
grep -q "swapchain recreated" "$dir/out" || { echo "FAIL: the window was never resized"; exit 1; }
python3 - "$timings" $(( (end - start) / 1000000 )) <<'PY' || exit 1
import json, sys
median, ms = json.load(open(sys.argv[1]))["cpu_frame_ms"]["median"], int(sys.argv[2])
print("the loop ended %d ms after the signal was sent; the median frame took %.0f ms" % (ms, median))
if ms > 1.5 * median + 50:
    sys.exit("FAIL: more than one and a half frames (and 50 ms) after the signal")
PY
echo "resize signal run ok"
