// Whether values are finite, read from their bits: an exponent of all ones is an infinity or a
// NaN. Unless a shader declares the SignedZeroInfNanPreserve execution mode, the Vulkan
// environment lets a compiler assume that no operand or result is NaN or infinite, and so fold
// isnan() and isinf() to false; an integer test on the bits is exempt from that (docs/numerics.md).
// Chapter 10's shading, colour functions and tone map, and chapter 11's particle update depend on it.
#ifndef VKT_FINITE_GLSL
#define VKT_FINITE_GLSL

//> finite
bool allFinite(vec3 v) {
    return !any(equal(floatBitsToUint(v) & 0x7f800000u, uvec3(0x7f800000u)));
}
bool allFinite(vec4 v) {
    return !any(equal(floatBitsToUint(v) & 0x7f800000u, uvec4(0x7f800000u)));
}
bool isFiniteValue(float x) {
    return (floatBitsToUint(x) & 0x7f800000u) != 0x7f800000u;
}
// x, with a NaN replaced by `ifNaN` and an infinity by the largest float of its sign, so that
// every comparison and clamp that follows is defined (clamp of a NaN is not).
float finiteOr(float x, float ifNaN) {
    const uint bits = floatBitsToUint(x);
    if ((bits & 0x7f800000u) != 0x7f800000u) return x;
    return (bits & 0x007fffffu) != 0u ? ifNaN : uintBitsToFloat((bits & 0x80000000u) | 0x7f7fffffu);
}
vec3 finiteOr(vec3 x, float ifNaN) {
    return vec3(finiteOr(x.r, ifNaN), finiteOr(x.g, ifNaN), finiteOr(x.b, ifNaN));
}
//< finite

#endif
