#!/usr/bin/env bash
# Chapter 11's substeps knob as a person turns it, under the Xvfb fixture's display:
#   particle_substeps.sh PROGRAM XSHOT IMGCHECK OUTDIR WxH SCENE [chapter flags...]
# SCENE (tests/data/particles/substeps_knob.json): two emitters of fixed lives, 1000 s and 0.1 s,
# that give birth to every particle at the first step, and a third of 1000 s whose first births
# are spread over its life, under gravity alone with the exact integrator, at 2 substeps; frames
# of exactly 1/60 s (--dt). In a window, S three times (4, 8,
# then 1 substep), a resize in between, each printing the new step and the plan with the new
# substeps. Then the particles as the run left them (--dump-particles), against what no count
# of steps changes: a life of L seconds is L/h steps of the last step h = 1/60 s, a particle's
# age after n frames is n/60 s less the lives (or the wait) before it, and it is where the closed
# form of a throw puts it at that age. The dump says the run changed its step. Exit 0, no validation message, at least one swapchain recreation.
set -euo pipefail
. "$(dirname "$0")/window_run.sh" # the helpers for a run in a window
window_setup "$@"
scene=$6
shift 6
start_window --overlay off --scene "$scene" --dt 0.016666666666666666 --dump-particles "$out/particles.json" "$@"
for n in 4 8 1; do
  xdotool windowfocus --sync "$wid" 2>/dev/null || true
  xdotool key --window "$wid" s
  logged_within "^knob: substeps $n \(S\)" "S printed no change to $n substeps"
  grep -qE "^knob: substeps $n \(S\): steps of [0-9.e-]+ s, $n a frame; " "$out/window.log" \
    || { cat "$out/window.log"; echo "S printed another change than to $n substeps"; exit 1; }
  logged_within "^particles: .*, $n substep\(s\) per frame at least," "no plan printed with $n substeps"
  xdotool windowsize "$wid" 400 300
  sleep 0.3
  xdotool windowsize "$wid" "$w" "$h"
  sleep 0.3
done
close_window "$xshot" $pid "$wid"
trap - EXIT
clean_run "particle substeps run" "$exit_code" "$out/window.log" "$out/window.err"
frames=$(sed -n 's/^frames rendered: //p' "$out/window.log")
/usr/bin/env python3 - "$out/particles.json" "$frames" <<'PY'
import json, sys
run = json.load(open(sys.argv[1]))
frames = int(sys.argv[2])
fail = []
if run.get("step_changed") is not True:
    fail.append("the dump does not say that the run changed its step")
if run["frame_steps"] != 1 or abs(run["step"] - 1 / 60) > 1e-9:
    fail.append("the clock after S: %s steps of %s s a frame, not 1 of 1/60 s" % (run["frame_steps"], run["step"]))
# The emitters' thirds of the count (emitterRanges: each its share, the rest to the last). The
# first two are born at the first step, and again at the step after their life ends: after n
# frames of one step of 1/60 s, a particle of L steps is ((n - 1) mod L) + 1 steps old, and has L
# minus that left. The third's first births are spread over its life (stagger): particle k waits
# k L0 / m steps of the first step h0 = 1/120 s (m of them; floored), so after n frames it waits
# that many seconds less n / 60, or has been born that long ago, within the rounding of three
# recounts (under one step of 1/60 s) and of the floor (half of one).
g = -9.81
count = len(run["particles"])
third = int(count * (1.0 / 3.0))
ranges = [(0, third), (third, third), (2 * third, count - 2 * third)]
emitters = [((0, 1, 0), (2, 6, 1), 1000 * 60, False), ((0, 3, 0), (-1, 2, 0), round(0.1 * 60), False),
            ((1, 0, 0), (0, 1, 0), 1000 * 60, True)]
if frames >= 1000 * 60:
    fail.append("%d frames: the 1000 s lives ended, and with them what the test checks" % frames)
waiting = born = 0
for e, ((first, m), (x0, v, life, stagger)) in enumerate(zip(ranges, emitters)):
    for k in range(m):
        i = first + k
        p = run["particles"][i]
        if stagger:
            wait = (k * (1000 * 120) // m) / 120.0 * 60  # in steps of 1/60 s
            if wait > frames + 2:  # still waiting: never born, nothing written but the wait
                waiting += 1
                if not (p[3] < 0 and p[7] == 0 and p[11] == 0):
                    fail.append("particle %d: waiting, yet w %s, life %s, size %s" % (i, p[3], p[7], p[11]))
                elif abs(-p[3] - (wait - frames)) > 1.5:
                    fail.append("particle %d: waits %s steps after %d frames, not %.1f" % (i, -p[3], frames, wait - frames))
                continue
            if wait >= frames - 2:
                continue  # born within the rounding of now: either state is right
            born += 1
            if p[7] != life or abs(p[3] - (life - (frames - wait))) > 1.5:
                fail.append("particle %d: life %s, %s left; born %.1f frames ago with %d" % (i, p[7], p[3], frames - wait, life))
            continue
        if p[7] != life:
            fail.append("particle %d: a life of %s steps at birth, not %d" % (i, p[7], life))
            continue
        if abs(p[11] - 0.05) > 1e-8:
            fail.append("particle %d: a billboard size of %r, not 0.05" % (i, p[11]))
        age = (frames - 1) % life + 1
        if p[3] != life - age:
            fail.append("particle %d: %s steps left after %d frames, not %d" % (i, p[3], frames, life - age))
        t = age / 60.0  # x0 + v t + g t^2 / 2: the exact integrator, in float
        want = [x0[0] + v[0] * t, x0[1] + v[1] * t + 0.5 * g * t * t, x0[2] + v[2] * t]
        for c in range(3):
            if abs(p[c] - want[c]) > 1e-4 * max(1.0, abs(want[c])):
                fail.append("particle %d: coordinate %d is %r after %.4f s, the closed form %r" % (i, c, p[c], t, want[c]))
if waiting == 0 or born == 0:
    fail.append("the staggered emitter has %d particle(s) waiting and %d born: the test needs both" % (waiting, born))
for f in fail[:10]:
    print(f)
if fail:
    print("%d problem(s) in the particles after the substeps knob" % len(fail))
    sys.exit(1)
print("%d particles after %d frames: lives counted in the new steps, positions on the closed form" % (len(run["particles"]), frames))
PY
echo "particle substeps ok"
