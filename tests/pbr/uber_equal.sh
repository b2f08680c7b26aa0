#!/bin/sh
# uber_equal.sh CHAPTER IMGCHECK REFERENCE SCENE OUT [SIZE [UBER_SHADERS]]: renders SCENE with its
# specialized pipelines and with --uber (strict validation, RGBA32F, SIZE, default 192x108; the
# uber run from the shader directory UBER_SHADERS when given), and checks that the 8-bit images
# agree within 1 and the float read-backs within 6e-5 relative plus 2^-19 of the image's
# brightest tenth. The bound: the two pipelines evaluate the same formulas from different SPIR-V,
# and a compiler may contract and reorder each differently (only `precise` forbids it).
# - Where nothing cancels, each is off from the exact value by what the precision rules allow for
#   one light's term and the sum (165u at worst, u = 2^-24: tests/pbr/chapter10.cmake derives it
#   for 10_pbr_reference).
# - A cosine of two unit vectors (N.L, N.V, V.H) is a sum of products: its error is absolute,
#   3u for the sum and about 6.5u for each vector's normalization, 16u in all. Fresnel's
#   (1 - V.H)^5 turns that into at most 6 times as much relative error (for F0 >= 0.04), and each
#   of the visibility's two factors N.V (1 - k) + k and N.L (1 - k) + k (k >= 1/8) into at most 7
#   times: 96u + 112u + 112u more. Twice (165u + 320u) is 5.8e-5.
# - Both lobes are multiplied by N.L, so near the terminator, where N.L is the small remainder of
#   a cancellation, a light's term K N.L is off by up to K times 16u in absolute terms, and the
#   two by 32u K = 2^-19 K. K, the radiance per unit cosine, is what a surface facing the light
#   gives; the value that a tenth of the image's non-zero channels exceed stands for it (the
#   brightest pixel would be a highlight, whose K is no terminator pixel's). Every test scene has
#   such surfaces (spheres); where one did not, the allowance would be too small and the check
#   fail, never pass wrongly.
# What the bound leaves out: near a sharp highlight D's sensitivity to the angle between N and H
# grows as 1/roughness; the scenes' highlights are where N.L is not small, and the relative part
# has held there on lavapipe, an H100 and an H200.
# A relative bound alone cannot hold at the terminator: 10_pbr_uber_equal_contracted renders with
# every dot product and cross product contracted into fmas, as a conformant compiler may, and at
# 480x270 pixels next to the terminator differ by 0.0028 relative.
set -e
chapter=$1 imgcheck=$2 reference=$3 scene=$4 out=$5 size=${6:-192x108} uberShaders=$7
rm -f "$out-specialized.png" "$out-specialized.pfm" "$out-uber.png" "$out-uber.pfm" # no earlier run's images
for mode in specialized uber; do
    flags=""
    [ $mode = uber ] && flags="--uber${uberShaders:+ --shader-dir $uberShaders}"
    # shellcheck disable=SC2086 # an empty flag is no word
    "$chapter" --headless --validation strict --size "$size" --hdr-format rgba32f --scene "$scene" $flags \
        --output "$out-$mode.png" --output-float "$out-$mode.pfm" >"$out-$mode.log" # set -e: its exit status counts
    grep "pipeline(s) built" "$out-$mode.log"
done
"$imgcheck" compare "$out-specialized.png" "$out-uber.png" 1 0
"$reference" --compare "$out-specialized.pfm" "$out-uber.pfm" 6e-5 1.9073486328125e-06
echo "uber equal"
