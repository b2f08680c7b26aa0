#!/usr/bin/env bash
# Chapter 10's knobs as a person turns them, under the Xvfb fixture's display:
#   knobs.sh PROGRAM XSHOT IMGCHECK OUTDIR WxH [chapter flags...]
# In a window at --dt 0 with the overlay hidden: + brightens the image and rebuilds nothing; T
# takes the next tone map, rebuilds its pipeline alone and prints the plan with it; M takes the
# next sample count the device offers, rebuilds the HDR pass and the scene's pipelines and prints
# the plan with it; Q twice takes the next two quality presets, each printing what it rebuilt;
# resizes in between. Each changes the image; the headless runs with the flags the knobs reached
# (--exposure, --tonemap, --msaa before Q; --quality after it) render what the window showed. Exit
# 0, no validation message, at least one swapchain recreation.
set -euo pipefail
. "$(dirname "$0")/window_run.sh" # the helpers for a run in a window
window_setup "$@"
shift 5
headless_frame "$out/start-headless.png" --overlay off "$@"

start_window --overlay off "$@"
shot start
"$imgcheck" compare "$out/start.png" "$out/start-headless.png" 2 0.001 || { echo "the window's first frame is not the headless image"; exit 1; }
xdotool windowfocus --sync "$wid" 2>/dev/null || true
xdotool key --window "$wid" equal
logged_within '^knob: exposure ' "+ printed no exposure"
shot_changed brighter start "+"
exposure=$(sed -n 's/^knob: exposure \([0-9.e+-]*\) (+\/-): nothing rebuilt$/\1/p' "$out/window.log" | tail -1)
[ -n "$exposure" ] || { cat "$out/window.log"; echo "+ printed no exposure"; exit 1; }
tonemap=$("$prog" --print-plan "$@" | grep -oE 'tone map [a-z-]+' | head -1 | sed 's/tone map //')
xdotool key --window "$wid" t
for s in 400x300 300x200 "$w"x"$h"; do
  xdotool windowsize "$wid" "${s%x*}" "${s#*x}"
  sleep 0.3
done
logged_within '^knob: tone map ' "T printed no tone map"
shot_changed toned brighter "T"
next=$(sed -n 's/^knob: tone map \([a-z-]*\) (T): the tone-map pipeline rebuilt in .* ms$/\1/p' "$out/window.log" | tail -1)
[ -n "$next" ] && [ "$next" != "$tonemap" ] || { cat "$out/window.log"; echo "T printed no other tone map"; exit 1; }
logged_within "^  every draw: .*tone map $next" "the plan printed after T does not name tone map $next"
xdotool key --window "$wid" m
logged_within '^knob: MSAA ' "M printed no sample count"
shot_changed sampled toned "M"
samples=$(sed -n 's/^knob: MSAA \([0-9]*\)x (M): the HDR pass, its images and the scene.s pipelines rebuilt in .* ms$/\1/p' "$out/window.log" | tail -1)
[ -n "$samples" ] || { cat "$out/window.log"; echo "M printed no sample count"; exit 1; }
logged_within "^  every draw: .*; $samples sample\\(s\\) per pixel" "the plan printed after M does not name $samples samples"
# Q: the next preset after the one the run started with, then the one after it. Each changes the
# image, and the last is what --quality renders headless with the exposure and tone map reached.
xdotool key --window "$wid" q
logged_within '^knob: quality ' "Q printed no quality preset"
shot_changed preset0 sampled "the first Q"
xdotool windowsize "$wid" 400 300
sleep 0.3
xdotool windowsize "$wid" "$w" "$h"
xdotool key --window "$wid" q
logged_within '^knob: quality ' "the second Q printed no quality preset" 2
shot_changed preset1 preset0 "the second Q"
mapfile -t presets < <(sed -n 's/^knob: quality \([a-z]*\) (Q): .* in .* ms$/\1/p' "$out/window.log")
[ "${#presets[@]}" -eq 2 ] && [ "${presets[0]}" != "${presets[1]}" ] \
  || { cat "$out/window.log"; echo "Q twice printed ${#presets[@]} preset(s): ${presets[*]}"; exit 1; }
# Each Q rebuilt the environment maps with its preset's sample counts (the scene has an image).
mapfile -t counts < <(sed -n 's/^knob: quality [a-z]* (Q): .*, environment samples \([0-9]*\)\/.*; the environment maps .* rebuilt in .* ms$/\1/p' "$out/window.log")
[ "${#counts[@]}" -eq 2 ] || { cat "$out/window.log"; echo "Q did not rebuild the environment maps each time"; exit 1; }
for c in "${counts[@]}"; do
  grep -qE "^environment light: .* irradiance [0-9.]+ \($c samples\)" "$out/window.log" \
    || { cat "$out/window.log"; echo "no environment map was built with $c irradiance samples"; exit 1; }
done
close_window "$xshot" $pid "$wid"
trap - EXIT
clean_run "knobs run" "$exit_code" "$out/window.log" "$out/window.err"
# What the knobs reached, as flags, headless: the same images as the window's.
headless_frame "$out/flags.png" --overlay off --exposure "$exposure" --tonemap "$next" --msaa "$samples" "$@"
"$imgcheck" compare "$out/sampled.png" "$out/flags.png" 2 0.001 || { echo "the knobs' settings as flags render another image"; exit 1; }
for i in 0 1; do
  headless_frame "$out/quality$i.png" --overlay off --exposure "$exposure" --tonemap "$next" --quality "${presets[$i]}" "$@"
  "$imgcheck" compare "$out/preset$i.png" "$out/quality$i.png" 2 0.001 \
    || { echo "Q's preset ${presets[$i]} renders another image than --quality ${presets[$i]}"; exit 1; }
done
# The comparisons can tell the presets apart: their headless images differ.
differs quality0 quality1 "--quality ${presets[1]} instead of ${presets[0]}"
echo "knobs ok"
