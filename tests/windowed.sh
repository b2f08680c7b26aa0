#!/usr/bin/env bash
# A windowed run as a person would do it, under the Xvfb fixture's display:
#   windowed.sh PROGRAM XSHOT IMGCHECK OUTDIR WxH [chapter flags...]
# renders the same frame headless first, starts the program in a window, resizes it several times,
# unmaps and maps it (the minimize/restore of a window-manager-less X server) and iconifies it,
# takes a screenshot, closes it (WM_DELETE_WINDOW, as a close button does), and checks: exit 0, no validation message, at least one
# swapchain recreation, and both the screenshot and the frame read back from the swapchain
# (--output) match the headless image.
set -euo pipefail
. "$(dirname "$0")/window_run.sh" # window_setup, headless_frame, window_of, close_window, clean_run
window_setup "$@"
shift 5
headless_frame "$out/headless.png" "$@"

"$prog" --validation strict --size "$size" --dt 0 --frames 100000 --output "$out/window-readback.png" "$@" >"$out/window.log" 2>"$out/window.err" &
pid=$!
trap 'kill $pid 2>/dev/null || true' EXIT
wid=$(window_of "$name") || { cat <<<"$wid"; exit 1; }
sleep 1
for s in 400x300 640x480 300x200 "$w"x"$h"; do
  xdotool windowsize "$wid" "${s%x*}" "${s#*x}"
  sleep 0.4
done
xdotool windowminimize "$wid" || true
sleep 0.4
xdotool windowunmap "$wid"
sleep 0.4
xdotool windowmap "$wid"
sleep 0.4
xdotool windowsize "$wid" "$w" "$h"
sleep 1.5
"$xshot" "$wid" "$out/window.png"
close_window "$xshot" $pid "$wid"
trap - EXIT
clean_run "windowed run" "$exit_code" "$out/window.log" "$out/window.err"
"$imgcheck" compare "$out/window.png" "$out/headless.png" 2 0.001
# The frame read back from the swapchain (--output, windowed) is the same image too.
"$imgcheck" compare "$out/window-readback.png" "$out/headless.png" 2 0.001
echo "windowed run ok: $recreations recreation(s), screenshot and read-back match the headless image"
