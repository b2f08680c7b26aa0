#!/usr/bin/env bash
# The orbit camera as a person steers it, under the Xvfb fixture's display:
#   orbit.sh PROGRAM XSHOT IMGCHECK OUTDIR WxH [chapter flags...]
# In a window at --dt 0, with resizes in between: the first frame is the headless image; a left
# drag changes it, and the orbit the program then prints (--camera-orbit ...), rendered headless,
# is the same image; R brings back the first frame bit for bit; the wheel and a right drag each
# change it again. Exit 0, no validation message, at least one swapchain recreation.
set -euo pipefail
. "$(dirname "$0")/window_run.sh" # the helpers for a run in a window
window_setup "$@"
shift 5
headless_frame "$out/home.png" "$@"

start_window "$@"
resize_storm() {
  for s in 400x300 300x200 "$w"x"$h"; do
    xdotool windowsize "$wid" "${s%x*}" "${s#*x}"
    sleep 0.3
  done
}
drag() { # drag BUTTON DX DY: pressed in the window's middle, moved in five steps, released
  local x=$((w / 2)) y=$((h / 2))
  xdotool mousemove --window "$wid" "$x" "$y" mousedown "$1"
  for i in 1 2 3 4 5; do
    xdotool mousemove --window "$wid" $((x + $2 * i / 5)) $((y + $3 * i / 5))
    sleep 0.05
  done
  xdotool mouseup "$1"
}

shot start
"$imgcheck" compare "$out/start.png" "$out/home.png" 2 0.001 || { echo "the window's first view is not the headless image"; exit 1; }
drag 1 60 30
shot turned
differs turned start "a left drag"
resize_storm
shot turned-resized
"$imgcheck" compare "$out/turned-resized.png" "$out/turned.png" 0 0 || { echo "a resize moved the camera"; exit 1; }
flag=$(sed -n 's/^camera: --camera-orbit \([^ ]*\)$/\1/p' "$out/window.log" | tail -1)
[ -n "$flag" ] || { cat "$out/window.log"; echo "the drag printed no --camera-orbit"; exit 1; }
xdotool windowfocus --sync "$wid" 2>/dev/null || true
xdotool key --window "$wid" r
shot reset
"$imgcheck" compare "$out/reset.png" "$out/start.png" 0 0 || { echo "R did not restore the first view bit for bit"; exit 1; }
grep -q '^camera: back home$' "$out/window.log" || { cat "$out/window.log"; echo "R printed no 'camera: back home'"; exit 1; }
xdotool click --window "$wid" --repeat 3 --delay 50 4
shot dollied
differs dollied reset "the wheel"
drag 3 40 -20
shot panned
differs panned dollied "a right drag"
grep -q '^camera: --camera-orbit .* panned from the scene' "$out/window.log" || { cat "$out/window.log"; echo "the pan was not reported"; exit 1; }
close_window "$xshot" $pid "$wid"
trap - EXIT
clean_run "orbit run" "$exit_code" "$out/window.log" "$out/window.err"

# The printed orbit, headless, is the view the drag left.
headless_frame "$out/flag.png" --camera-orbit "$flag" "$@"
"$imgcheck" compare "$out/turned.png" "$out/flag.png" 2 0.001 \
  || { echo "--camera-orbit $flag does not give the view the drag left"; exit 1; }
echo "orbit camera ok: a drag, the wheel and a pan each moved it, R restored the first view, --camera-orbit $flag reproduces the drag"
