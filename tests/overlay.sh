#!/usr/bin/env bash
# Chapter 10's overlay as a person toggles it, under the Xvfb fixture's display:
#   overlay.sh PROGRAM XSHOT IMGCHECK OUTDIR WxH [chapter flags...]
# Headless first, one frame each: --overlay off renders the same image bit for bit as no flag, and times no
# "overlay pass" in --timings; --overlay on draws the panel (the image differs, within the panel's
# top-left corner of the frame) and times its pass. Then in a window at --dt 0, where the overlay
# is on by default: the first frame differs from the headless image without it; O hides it (the
# screenshot is then the headless image), resizes in between; O shows it again. Exit 0, no
# validation message, at least one swapchain recreation.
set -euo pipefail
. "$(dirname "$0")/window_run.sh" # the helpers for a run in a window
window_setup "$@"
shift 5
headless_frame "$out/default.png" "$@"
headless_frame "$out/off.png" --overlay off --timings "$out/off.json" "$@"
headless_frame "$out/on.png" --overlay on --timings "$out/on.json" "$@"
"$imgcheck" compare "$out/off.png" "$out/default.png" 0 0 || { echo "--overlay off changed the image"; exit 1; }
"$imgcheck" differ "$out/on.png" "$out/off.png" 0 1e-9 >/dev/null || { echo "--overlay on drew nothing"; exit 1; }
grep -q '"overlay pass"' "$out/on.json" || { echo "--overlay on: no overlay pass timed"; exit 1; }
if grep -q '"overlay pass"' "$out/off.json"; then echo "--overlay off: an overlay pass was recorded"; exit 1; fi
# The panel is the image's top-left part: the bottom-right quarter is untouched.
/usr/bin/python3 - "$out/on.png" "$out/off.png" <<'PY' || exit 1
import sys
import numpy as np
from skimage.io import imread
on, off = (imread(p).astype(int) for p in sys.argv[1:3])
h, w = on.shape[:2]
if (on[h // 2:, w // 2:] != off[h // 2:, w // 2:]).any():
    sys.exit("the panel reached the bottom-right quarter")
PY

start_window "$@"
shot shown
"$imgcheck" differ "$out/shown.png" "$out/off.png" 2 0.001 >/dev/null || { echo "a window starts without the overlay"; exit 1; }
xdotool windowfocus --sync "$wid" 2>/dev/null || true
xdotool key --window "$wid" o
logged_within '^overlay off \(O\)$' "O printed nothing"
for s in 400x300 300x200 "$w"x"$h"; do
  xdotool windowsize "$wid" "${s%x*}" "${s#*x}"
  sleep 0.3
done
shot_like hidden off "O did not hide the overlay"
xdotool key --window "$wid" o
logged_within '^overlay on \(O\)$' "a second O printed nothing"
shot_changed again hidden "a second O"
close_window "$xshot" $pid "$wid"
trap - EXIT
clean_run "overlay run" "$exit_code" "$out/window.log" "$out/window.err"
grep -q '^overlay off (O)$' "$out/window.log" && grep -q '^overlay on (O)$' "$out/window.log" \
  || { echo "the toggles were not reported"; exit 1; }
echo "overlay ok"
