#!/usr/bin/env bash
# The lessons stand without the test harness: builds chapters 01-06 with VKT_LESSON_ONLY (harness/
# replaced by no-ops, frame_harness_none.cpp) and runs them as a learner would, under the Xvfb
# fixture's display with strict validation:
#   lesson_only.sh SOURCE_DIR BUILD_DIR XSHOT IMGCHECK FULL_BIN_DIR OUTDIR
# Chapters 03, 04 and 06 open their window, are resized (a swapchain recreation), and closed as a
# close button does; each must exit 0 with no validation message. Chapter 06's window must show
# what the full build renders headless, and chapter 05 (headless by design: a compute shader and
# its own read-back, no frame loop) must write the same image as the full build. A headless run
# of chapter 06, and --output, must be refused: those are the harness's.
set -euo pipefail
src=$1 build=$2 xshot=$3 imgcheck=$4 full=$5 out=$6
mkdir -p "$out"
cmake -S "$src" -B "$build" -G Ninja -DVKT_LESSON_ONLY=ON -DVKT_WERROR=ON -DCMAKE_BUILD_TYPE=Release >"$out/configure.log" 2>&1 \
  || { cat "$out/configure.log"; echo "lesson-only configure failed"; exit 1; }
cmake --build "$build" --target 03_swapchain 04_render_pass 05_shaders 06_pipeline >"$out/build.log" 2>&1 \
  || { tail -40 "$out/build.log"; echo "lesson-only build failed"; exit 1; }
# Nothing of the real harness is linked in.
if nm -C "$build/bin/06_pipeline" | grep -q "recordReadback"; then echo "the lesson-only build links the read-back"; exit 1; fi

. "$(dirname "$0")/window_run.sh"
windowed() { # windowed CHAPTER [SHOT]: open, resize, (screenshot), close
  local name=$1 shot=${2:-} pid wid
  "$build/bin/$name" --validation strict --size 160x120 >"$out/$name.log" 2>"$out/$name.err" &
  pid=$!
  wid=$(window_of "$name") || { kill $pid 2>/dev/null || true; cat <<<"$wid"; exit 1; }
  sleep 0.5
  xdotool windowsize "$wid" 200 150
  sleep 0.5
  xdotool windowsize "$wid" 160 120
  sleep 1
  [ -z "$shot" ] || "$xshot" "$wid" "$shot"
  close_window "$xshot" $pid "$wid"
  clean_run "$name" "$exit_code" "$out/$name.log" "$out/$name.err"
  echo "$name: windowed, lesson only, $recreations recreation(s), clean"
}
windowed 03_swapchain
windowed 04_render_pass
windowed 06_pipeline "$out/06_window.png"
"$full/06_pipeline" --headless --validation strict --size 160x120 --output "$out/06_full.png" >/dev/null
"$imgcheck" compare "$out/06_window.png" "$out/06_full.png" 2 0.001
"$build/bin/05_shaders" --validation strict --size 64x48 --output "$out/05_lesson.png" >"$out/05.log" 2>&1 \
  || { cat "$out/05.log"; echo "05_shaders: failed"; exit 1; }
"$full/05_shaders" --validation strict --size 64x48 --output "$out/05_full.png" >/dev/null
"$imgcheck" compare "$out/05_lesson.png" "$out/05_full.png" 0 0
rc=0
DISPLAY= "$build/bin/06_pipeline" --headless --validation strict >"$out/headless.log" 2>&1 || rc=$?
grep -q "this build has none (VKT_LESSON_ONLY)" "$out/headless.log" && [ "$rc" -eq 1 ] \
  || { cat "$out/headless.log"; echo "a headless lesson-only run was not refused (exit $rc)"; exit 1; }
# An output flag is refused before the first frame, and nothing is written.
rc=0
"$build/bin/06_pipeline" --validation strict --output "$out/refused.png" >"$out/refused.log" 2>&1 || rc=$?
grep -q "^06_pipeline: error: --output, --output-float and --timings: the test harness does that" "$out/refused.log" \
  && [ "$rc" -eq 1 ] && [ ! -e "$out/refused.png" ] \
  || { cat "$out/refused.log"; echo "--output in a lesson-only run was not refused (exit $rc)"; exit 1; }
echo "lesson-only build ok: chapters 03, 04 and 06 windowed, 05 as the full build, headless and --output refused"
