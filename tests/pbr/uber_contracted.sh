#!/bin/sh
# uber_contracted.sh CHAPTER IMGCHECK REFERENCE GLSLANG SHADERS_SRC SHADERS_BUILT SCENE OUT SIZE:
# compiles pbr.frag with tests/pbr/contracted/contract.glsl included first (every dot and cross
# product as fused multiply-adds) into a copy of the built shaders, and runs uber_equal.sh with
# the uber pipeline from that copy: what another conformant compiler may make of the same source
# still agrees with the specialized pipelines within uber_equal.sh's bound.
set -e
chapter=$1 imgcheck=$2 reference=$3 glslang=$4 src=$5 built=$6 scene=$7 out=$8 size=$9
here=$(cd "$(dirname "$0")" && pwd)
rm -rf "$out-src" "$out-shaders"
cp -r "$src" "$out-src"
cp -r "$built" "$out-shaders"
cp "$here/contracted/contract.glsl" "$out-src/include/contract.glsl"
sed 's|^#include "include/brdf.glsl"|#include "include/contract.glsl"\n&|' "$src/pbr.frag" >"$out-src/pbr.frag"
grep -q 'include/contract.glsl' "$out-src/pbr.frag"
"$glslang" -V --target-env vulkan1.2 --quiet -o "$out-shaders/pbr.frag.spv" "$out-src/pbr.frag" >/dev/null
cmp -s "$built/pbr.frag.spv" "$out-shaders/pbr.frag.spv" && { echo "FAIL: the contracted shader is the built one"; exit 1; }
sh "$here/uber_equal.sh" "$chapter" "$imgcheck" "$reference" "$scene" "$out" "$size" "$out-shaders"
