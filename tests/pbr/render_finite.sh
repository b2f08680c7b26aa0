#!/bin/sh
# render_finite.sh CHAPTER REFERENCE SCENE OUT BOUND [chapter flags...]: renders SCENE headless under
# strict validation at an odd size (so that a pixel centre lies on the camera's axis) and checks that
# the float read-back is finite with luminance at most BOUND. With VKT_EXPECT_NOT_FINITE=1 the check
# must fail instead (the guide's functions, kept to show what the guards prevent).
set -e
chapter=$1 reference=$2 scene=$3 out=$4 bound=$5
shift 5
"$chapter" --headless --validation strict --size 321x181 --scene "$scene" --output "$out.png" --output-float "$out.pfm" "$@"
if [ "${VKT_EXPECT_NOT_FINITE:-0}" = 1 ]; then
    if "$reference" --finite "$out.pfm" "$bound"; then exit 1; fi
    echo "render_finite: not finite, as expected"
else
    "$reference" --finite "$out.pfm" "$bound"
fi
