#!/usr/bin/env bash
# Frame rate of every rendering chapter, windowed under Xvfb and headless, at 800x600 with
# validation off: frames per second and CPU milliseconds per frame.
#   [ROUNDS=5] [CHAPTERS="03_swapchain ..."] bench/frame_rate.sh OUTDIR BUILD_DIR [BASELINE_BUILD_DIR]
# With a baseline build, each measurement alternates baseline and build, ROUNDS times, and the
# report gives the medians and their ratio. A run's time is the wall time of a long run minus that
# of a 100-frame run, so start-up and teardown cancel; CPU time is user + system time, likewise.
# Xvfb is started on a free display and warmed with one untimed windowed run first (the first
# client of a fresh server pays for its set-up).
set -euo pipefail
out=${1:?output directory}
build=${2:?build directory}
base=${3:-}
rounds=${ROUNDS:-5}
chapters=${CHAPTERS:-03_swapchain 04_render_pass 06_pipeline 07_buffers 08_textures 09_depth}
mkdir -p "$out"
export XDG_RUNTIME_DIR=${XDG_RUNTIME_DIR:-$(mktemp -d)}
chmod 700 "$XDG_RUNTIME_DIR"

exec 3< <(Xvfb -displayfd 1 -screen 0 1280x1024x24 -nolisten tcp 2>/dev/null)
read -r display <&3
xvfb_pid=$(pgrep -n Xvfb)
trap 'kill $xvfb_pid 2>/dev/null || true' EXIT
export DISPLAY=":$display"

# time_run BIN CHAPTER MODE FRAMES: prints "wall_seconds cpu_seconds" (bash's time, in ms steps)
time_run() {
  local bin=$1 chapter=$2 mode=$3 frames=$4 extra=() TIMEFORMAT='%3R %3U %3S'
  [ "$mode" = headless ] && extra=(--headless)
  { time "$bin/$chapter" --validation off --size 800x600 --frames "$frames" "${extra[@]}" >/dev/null 2>&1; } 2>"$out/.t"
  awk '{printf "%.4f %.4f\n", $1, $2 + $3}' "$out/.t"
}
# measure BIN CHAPTER MODE: prints "fps cpu_ms_per_frame" from the difference of a long and a
# short run (1000 frames more windowed, 5000 more headless, where frames are much cheaper)
measure() {
  local a b n=1000
  [ "$3" = headless ] && n=5000
  a=$(time_run "$1" "$2" "$3" 100)
  b=$(time_run "$1" "$2" "$3" $((100 + n)))
  awk -v a="$a" -v b="$b" -v n=$n 'BEGIN { split(a, x, " "); split(b, y, " ");
    w = y[1] - x[1]; c = y[2] - x[2]; if (w <= 0) w = 1e-9;
    printf "%.1f %.4f\n", n / w, 1000 * c / n }'
}
median() { sort -g | awk '{ v[NR] = $1 } END { print (NR % 2) ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2 }'; }

time_run "$build/bin" 03_swapchain windowed 100 >/dev/null # warm the server
csv="$out/frame_rate.csv"
echo "chapter,mode,build,round,fps,cpu_ms_per_frame" >"$csv"
for chapter in $chapters; do
  for mode in windowed headless; do
    for round in $(seq 1 "$rounds"); do
      if [ -n "$base" ]; then
        read -r fps cpu < <(measure "$base/bin" $chapter $mode)
        echo "$chapter,$mode,baseline,$round,$fps,$cpu" >>"$csv"
      fi
      read -r fps cpu < <(measure "$build/bin" $chapter $mode)
      echo "$chapter,$mode,build,$round,$fps,$cpu" >>"$csv"
    done
    echo "$chapter $mode done" >&2
  done
done

{
  echo "# Frame rate, $(uname -n), $(nproc) cores, $(date -u +%Y-%m-%d)"
  echo
  echo "800x600, validation off, FIFO; median of $rounds alternating rounds; device: $("$build/bin/02_device" 2>/dev/null | sed -n 's/^chosen: \[[0-9]*\] \(.*\) (.*$/\1/p')."
  echo
  if [ -n "$base" ]; then
    echo "| chapter | mode | baseline fps | fps | ratio | baseline CPU ms/frame | CPU ms/frame |"
    echo "| --- | --- | --- | --- | --- | --- | --- |"
  else
    echo "| chapter | mode | fps | CPU ms/frame |"
    echo "| --- | --- | --- | --- |"
  fi
  for chapter in $chapters; do
    for mode in windowed headless; do
      f=$(awk -F, -v c=$chapter -v m=$mode '$1==c && $2==m && $3=="build" {print $5}' "$csv" | median)
      u=$(awk -F, -v c=$chapter -v m=$mode '$1==c && $2==m && $3=="build" {print $6}' "$csv" | median)
      if [ -n "$base" ]; then
        bf=$(awk -F, -v c=$chapter -v m=$mode '$1==c && $2==m && $3=="baseline" {print $5}' "$csv" | median)
        bu=$(awk -F, -v c=$chapter -v m=$mode '$1==c && $2==m && $3=="baseline" {print $6}' "$csv" | median)
        echo "| $chapter | $mode | $bf | $f | $(awk -v a="$f" -v b="$bf" 'BEGIN { printf "%.2fx", a / b }') | $bu | $u |"
      else
        echo "| $chapter | $mode | $f | $u |"
      fi
    done
  done
} >"$out/frame_rate.md"
cat "$out/frame_rate.md"
