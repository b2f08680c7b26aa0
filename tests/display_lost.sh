#!/usr/bin/env bash
# display_lost.sh PROGRAM OUTPUT LINE [chapter flags...]: a windowed run whose X server is killed
# while it renders (half a second after stdout's last line before the frame loop, LINE, a regular
# expression), on a server of its own (the Xvfb fixture's serves the other windowed tests). Xlib's
# default answer is "X connection to :N broken" and exit(1), with no teardown and no output; the
# run must instead end as if its window had been closed: one warning, exit 0, no validation
# message, OUTPUT written from the last frame rendered, within a few seconds.
set -u
prog=$1 output=$2 line=$3
shift 3
rm -f "$output"
dir=$(mktemp -d)
xpid=
pid=
trap 'kill $pid $xpid 2>/dev/null; rm -rf "$dir"' EXIT # xvfb.sh stops a server that did not start
"$(dirname "$0")/xvfb.sh" start "$dir/x" >/dev/null || { echo "FAIL: Xvfb did not start"; exit 1; }
xpid=$(cat "$dir/x/xvfb.pid")
export DISPLAY=:$(cat "$dir/x/display")
# Line by line (stdbuf), so that the loop's start is seen as it is printed.
stdbuf -oL "$prog" --validation strict --frames 1000000 --output "$output" "$@" >"$dir/out" 2>"$dir/err" &
pid=$!
for _ in $(seq 1 300); do grep -q "$line" "$dir/out" && break; sleep 0.1; done
grep -q "$line" "$dir/out" || { echo "FAIL: stdout never showed /$line/"; cat "$dir/out" "$dir/err"; exit 1; }
sleep 0.5
kill -9 "$xpid"
for _ in $(seq 1 50); do kill -0 "$xpid" 2>/dev/null || break; sleep 0.1; done
for _ in $(seq 1 100); do kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done
if kill -0 "$pid" 2>/dev/null; then echo "FAIL: still running 10 s after its display was lost"; exit 1; fi
wait "$pid"
rc=$?
cat "$dir/out"
cat "$dir/err" >&2
[ "$rc" -eq 0 ] || { echo "FAIL: exit code $rc, expected 0"; exit 1; }
grep -q "the X display was lost" "$dir/err" || { echo "FAIL: no line saying the display was lost"; exit 1; }
! grep -q "X connection to\|^Xlib:\|\[validation\|Segmentation\|Aborted" "$dir/err" ||
  { echo "FAIL: Xlib's exit, a request on the broken display, a validation message or a crash"; exit 1; }
[ "$(head -c 4 "$output" 2>/dev/null | od -An -tx1 | tr -d ' ')" = 89504e47 ] || { echo "FAIL: $output is not a PNG"; exit 1; }
echo "display lost run ok"
