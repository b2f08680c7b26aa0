#!/usr/bin/env bash
# Chapter 11's integrator knob as a person turns it, under the Xvfb fixture's display:
#   particle_knobs.sh PROGRAM XSHOT IMGCHECK OUTDIR WxH [chapter flags...]
# In a window: I twice, each printing that the update's pipeline was rebuilt for the next
# integrator, with as many SPIR-V instructions as --integrator gives it headless, and then the
# particles' plan naming it; a resize in between. Exit 0, no validation
# message, at least one swapchain recreation.
set -euo pipefail
. "$(dirname "$0")/window_run.sh" # the helpers for a run in a window
window_setup "$@"
shift 5
first=$("$prog" --print-plan "$@" | sed -n 's/.*, integrator \([a-z0-9-]*\),.*/\1/p' | head -1)
[ -n "$first" ] || { echo "--print-plan names no integrator"; exit 1; }
start_window "$@"
xdotool windowfocus --sync "$wid" 2>/dev/null || true
xdotool key --window "$wid" i
logged_within '^knob: integrator ' "I printed no integrator"
xdotool windowsize "$wid" 400 300
sleep 0.5
xdotool windowsize "$wid" "$w" "$h"
sleep 0.5
xdotool windowfocus --sync "$wid" 2>/dev/null || true
xdotool key --window "$wid" i
logged_within '^knob: integrator ' "the second I printed no integrator" 2
close_window "$xshot" $pid "$wid"
trap - EXIT
clean_run "particle knobs run" "$exit_code" "$out/window.log" "$out/window.err"
mapfile -t turned < <(sed -n 's/^knob: integrator \([a-z0-9-]*\) (I): the update pipeline rebuilt in .* ms, .*$/\1/p' "$out/window.log")
mapfile -t sizes < <(sed -n 's/^knob: integrator .* (I): the update pipeline rebuilt in .* ms, \([0-9]*\) SPIR-V instructions$/\1/p' "$out/window.log")
[ "${#turned[@]}" -eq 2 ] || { echo "I twice printed ${#turned[@]} rebuilt update(s)"; exit 1; }
[ "${turned[0]}" != "$first" ] && [ "${turned[1]}" != "${turned[0]}" ] || { echo "I did not take the next integrator: $first, ${turned[*]}"; exit 1; }
for i in 0 1; do
  t=${turned[$i]}
  grep -qE "^particles: .*, integrator $t," "$out/window.log" || { echo "no plan printed with integrator $t"; exit 1; }
  # The rebuilt update is the one --integrator makes: the same specialized shader, as long.
  made=$("$prog" --headless --validation strict --size "$size" --frames 1 --integrator "$t" "$@" |
    sed -n 's/^particle update: .*, \([0-9]*\) SPIR-V instructions, .*/\1/p')
  [ -n "$made" ] && [ "$made" = "${sizes[$i]}" ] \
    || { echo "integrator $t: the knob's update has ${sizes[$i]:-no} instructions, --integrator's ${made:-none}"; exit 1; }
done
echo "particle knobs ok"
