#!/bin/sh
# fragment_ratio.sh CHAPTER MIN_RATIO FLAGS...: renders chapter 10's default scene twice with
# --count-fragments, at 1x and with FLAGS, and checks that the second ran the fragment shader at
# least MIN_RATIO times as often. Sample shading at 4x must shade every sample: 4x the
# invocations of 1x less the samples that partly covered edge pixels leave out.
set -e
chapter=$1 ratio=$2
shift 2
count() { "$chapter" --headless --validation strict --size 160x90 --count-fragments "$@" |
  sed -n 's/^fragment shader invocations in the HDR pass: //p'; }
one=$(count)
many=$(count "$@")
echo "fragment shader invocations: $one at 1x, $many with $*"
awk -v a="$one" -v b="$many" -v r="$ratio" 'BEGIN { if (a > 0 && b >= r * a) { printf "ratio %.2f, at least %s: ok\n", b / a, r; exit 0 }
  printf "ratio %.2f, below %s\n", b / a, r; exit 1 }'
