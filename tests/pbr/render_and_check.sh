#!/bin/sh
# render_and_check.sh CHAPTER REFERENCE SCENE OUT [chapter flags...] [--check reference flags...]:
# renders SCENE headless under strict validation, then checks the float read-back with the
# double-precision reference (flags after --check go to it; --expect OTHER.json first compares
# with OTHER's reference instead).
set -e
chapter=$1 reference=$2 scene=$3 out=$4
shift 4
flags=""
while [ $# -gt 0 ] && [ "$1" != "--check" ]; do
    flags="$flags $1"
    shift
done
[ "${1:-}" = "--check" ] && shift
# --expect OTHER.json: compare with the reference of another scene (one that must differ).
expected=$scene
if [ "${1:-}" = "--expect" ]; then
    expected=$2
    shift 2
fi
# shellcheck disable=SC2086 # the chapter's flags are words
"$chapter" --headless --validation strict --size 480x270 --scene "$scene" --output "$out.png" --output-float "$out.pfm" $flags
"$reference" "$expected" "$out.pfm" "$@"
