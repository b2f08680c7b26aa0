# Sourced by the tests that drive a chapter's window under the Xvfb fixture's display (windowed.sh,
# lesson_only.sh, and the scripts that steer a run): starting the program in a window, finding it,
# taking screenshots, closing it as a close button does, and judging the run.
# Each function prints what failed and exits 1.

# window_of NAME: the id of the visible window titled NAME, waited for up to 30 s.
window_of() {
  local wid
  wid=$(timeout 30 xdotool search --sync --onlyvisible --name "^$1\$" | head -1 || true)
  [ -n "$wid" ] || { echo "$1: no window appeared"; exit 1; }
  echo "$wid"
}

# close_window XSHOT PID WID: WM_DELETE_WINDOW (xshot --close), then up to 30 s for PID (a child
# of the calling shell: call this directly, not in $(...)) to end; sets exit_code to its exit code.
close_window() {
  local xshot=$1 pid=$2 wid=$3
  "$xshot" --close "$wid"
  for _ in $(seq 1 150); do kill -0 "$pid" 2>/dev/null || break; sleep 0.2; done
  if kill -0 "$pid" 2>/dev/null; then kill "$pid" 2>/dev/null || true; echo "the program did not close when asked"; exit 1; fi
  exit_code=0
  wait "$pid" || exit_code=$?
}

# clean_run WHAT RC LOG ERR: exit code 0, no validation message in ERR, and at least one
# swapchain recreation in LOG (the run was resized); sets recreations to their number.
clean_run() {
  local what=$1 rc=$2 log=$3 err=$4 n
  cat "$log"
  cat "$err" >&2
  [ "$rc" -eq 0 ] || { echo "$what: exited $rc"; exit 1; }
  if grep -qE '\[(validation|general|performance) (error|warning)\]' "$err"; then echo "$what: validation messages"; exit 1; fi
  n=$(sed -n 's/^swapchain recreations: //p' "$log")
  [ "${n:-0}" -ge 1 ] || { echo "$what: no swapchain recreation was logged"; exit 1; }
  recreations=$n
}

# window_setup PROGRAM XSHOT IMGCHECK OUTDIR WxH ...: the arguments every windowed script takes
# first (the caller then shifts 5 to keep the chapter's flags), as prog, xshot, imgcheck, out,
# size, and the program's name, width and height; makes OUTDIR.
window_setup() {
  prog=$1 xshot=$2 imgcheck=$3 out=$4 size=$5
  name=$(basename "$prog")
  w=${size%x*} h=${size#*x}
  mkdir -p "$out"
}

# headless_frame FILE [flags...]: the frame rendered headless at --dt 0 under strict validation,
# at the window's size, into FILE (its output in FILE.log).
headless_frame() {
  local file=$1
  shift
  "$prog" --headless --validation strict --size "$size" --dt 0 --output "$file" "$@" >"$file.log" 2>&1 \
    || { cat "$file.log"; echo "headless run failed: $*"; exit 1; }
}

# start_window [flags...]: the program in a window at --dt 0 under strict validation, until it is
# closed, its output in OUTDIR/window.log and window.err; sets pid and wid (the window's id), and
# kills the program if the script ends before it does.
start_window() {
  "$prog" --validation strict --size "$size" --dt 0 --frames 100000 "$@" >"$out/window.log" 2>"$out/window.err" &
  pid=$!
  trap 'kill $pid 2>/dev/null || true' EXIT
  wid=$(window_of "$name") || { cat <<<"$wid"; exit 1; }
  sleep 1
}

# shot NAME: a screenshot of the window into OUTDIR/NAME.png, once the program has rendered what
# the last input asked for.
shot() {
  sleep 1
  "$xshot" "$wid" "$out/$1.png"
}

# differs A B WHAT: OUTDIR/A.png and OUTDIR/B.png, of the same size, differ in at least one pixel,
# or WHAT did not change the image (a missing file or another size fails too).
differs() {
  "$imgcheck" differ "$out/$1.png" "$out/$2.png" 0 1e-9 >/dev/null 2>&1 || { echo "$3 did not change the image"; exit 1; }
}

# logged_within REGEX WHAT [N]: waits up to 60 s for N lines (default 1) of OUTDIR/window.log to
# match REGEX (what the program prints once an input has taken effect), or WHAT failed.
logged_within() {
  for _ in $(seq 1 600); do [ "$(grep -cE "$1" "$out/window.log" || true)" -ge "${3:-1}" ] && return; sleep 0.1; done
  cat "$out/window.log"
  echo "$2"
  exit 1
}

# shot_changed NAME OLD WHAT: a screenshot into OUTDIR/NAME.png that differs from OUTDIR/OLD.png,
# retaken each second for up to 20 s (a loaded machine may take that long to present the frame an
# input changed), or WHAT did not change the image.
shot_changed() {
  for _ in $(seq 1 20); do
    shot "$1"
    "$imgcheck" differ "$out/$1.png" "$out/$2.png" 0 1e-9 >/dev/null 2>&1 && return 0
  done
  echo "$3 did not change the image"
  exit 1
}

# shot_like NAME REF WHAT: a screenshot into OUTDIR/NAME.png within 2 of OUTDIR/REF.png in all but
# 0.1% of the pixels, retaken each second for up to 20 s, or WHAT failed.
shot_like() {
  for _ in $(seq 1 20); do
    shot "$1"
    "$imgcheck" compare "$out/$1.png" "$out/$2.png" 2 0.001 >/dev/null 2>&1 && return 0
  done
  "$imgcheck" compare "$out/$1.png" "$out/$2.png" 2 0.001
  echo "$3"
  exit 1
}
