#!/bin/sh
# render_tonemap.sh CHAPTER REFERENCE SCENE OUT EXPOSURE TONEMAP [reference flags...]: renders SCENE
# headless under strict validation with the tone map and exposure given, then compares its 8-bit
# image with the float read-back through the double-precision tone map the flags name.
set -e
chapter=$1 reference=$2 scene=$3 out=$4 exposure=$5 tonemap=$6
shift 6
"$chapter" --headless --validation strict --size 321x181 --scene "$scene" --exposure "$exposure" --tonemap "$tonemap" \
    --output "$out.png" --output-float "$out.pfm"
"$reference" "$out.pfm" "$out.png" "$exposure" "$@"
