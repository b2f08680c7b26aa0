// Whether values are finite, read from their bits: an exponent of all ones is an infinity or a
// NaN. Unless a shader declares the SignedZeroInfNanPreserve execution mode, the Vulkan
// environment lets a compiler assume that no operand or result is NaN or infinite, and so fold
// isnan() and isinf() to false; an integer test on the bits is exempt from that (docs/numerics.md).
// Chapter 10's tone map and chapter 11's particle update depend on it.
#ifndef VKT_FINITE_GLSL
#define VKT_FINITE_GLSL

//> finite
bool allFinite(vec3 v) {
    return !any(equal(floatBitsToUint(v) & 0x7f800000u, uvec3(0x7f800000u)));
}
bool allFinite(vec4 v) {
    return !any(equal(floatBitsToUint(v) & 0x7f800000u, uvec4(0x7f800000u)));
}
//< finite

#endif
