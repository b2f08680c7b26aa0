#!/usr/bin/env bash
# The Xvfb fixture of CTest: `xvfb.sh start DIR` starts a server on a free display, writes the
# display number to DIR/display and its PID to DIR/xvfb.pid; `xvfb.sh stop DIR` stops that PID.
set -euo pipefail
cmd=${1:?start or stop}
dir=${2:?state directory}
mkdir -p "$dir"
case "$cmd" in
start)
  if [ -f "$dir/xvfb.pid" ] && kill -0 "$(cat "$dir/xvfb.pid")" 2>/dev/null; then
    kill "$(cat "$dir/xvfb.pid")" || true
  fi
  rm -f "$dir/display" "$dir/xvfb.pid"
  command -v Xvfb >/dev/null || { echo "Xvfb is not installed (Debian: xvfb)" >&2; exit 1; }
  # -displayfd: the server picks a free display and writes its number to fd 3 once it accepts clients.
  Xvfb -displayfd 3 -screen 0 1280x1024x24 -nolisten tcp -noreset 3>"$dir/display.tmp" >"$dir/xvfb.log" 2>&1 &
  echo $! >"$dir/xvfb.pid"
  for _ in $(seq 1 100); do
    if [ -s "$dir/display.tmp" ]; then
      mv "$dir/display.tmp" "$dir/display"
      echo "Xvfb pid $(cat "$dir/xvfb.pid") on :$(cat "$dir/display")"
      exit 0
    fi
    kill -0 "$(cat "$dir/xvfb.pid")" 2>/dev/null || break
    sleep 0.1
  done
  echo "Xvfb did not start; its log:" >&2
  cat "$dir/xvfb.log" >&2 || true
  kill "$(cat "$dir/xvfb.pid")" 2>/dev/null || true # one that is still starting is not left behind
  rm -f "$dir/xvfb.pid"
  exit 1
  ;;
stop)
  if [ -f "$dir/xvfb.pid" ]; then
    pid=$(cat "$dir/xvfb.pid")
    kill "$pid" 2>/dev/null || true
    for _ in $(seq 1 50); do kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done
    kill -9 "$pid" 2>/dev/null || true
    rm -f "$dir/xvfb.pid" "$dir/display"
    echo "Xvfb pid $pid stopped"
  fi
  ;;
*) echo "usage: xvfb.sh start|stop DIR" >&2; exit 2 ;;
esac
