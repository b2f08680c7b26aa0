// Chapter 10's colour functions: exposure and tone mapping from linear HDR to [0, 1], and the sRGB
// transfer functions. The renderer and the numerics harness (tests/numerics) compile this file.
// Each takes any float, negatives, denormals and 1e30 included, and returns a finite value.
#ifndef VKT_COLOUR_GLSL
#define VKT_COLOUR_GLSL

//> colour
// IEC 61966-2-1: linear [0, 1] to the sRGB encoding. `x > 0.0 ? ... : 0.0` also maps NaN to 0,
// which clamp() is not required to do.
float srgbEncode(float linear) {
    const float c = linear > 0.0 ? min(linear, 1.0) : 0.0;
    return c <= 0.0031308 ? 12.92 * c : 1.055 * pow(c, 1.0 / 2.4) - 0.055;
}

// The inverse: sRGB-encoded [0, 1] to linear. (Decoding with pow(c, 2.2) is off by up to 0.0085,
// and near black by a factor of about 20: at c = 0.01 it gives 4.0e-5 instead of 7.7e-4, because
// the curve is a line there, not a power.)
float srgbDecode(float encoded) {
    const float c = encoded > 0.0 ? min(encoded, 1.0) : 0.0;
    return c <= 0.04045 ? c / 12.92 : pow((c + 0.055) / 1.055, 2.4);
}

// Reinhard: x / (1 + x), never above 1. Negative input (none is physical) maps to 0. The input is
// capped at 1e30: the precision rules bound x / y only for |y| up to 2^126, and an implementation
// that divides by multiplying with 1/y gets 0 for y = 3.4e38 (the H100 does).
float reinhard(float x) {
    const float c = clamp(x, 0.0, 1e30);
    return c / (1.0 + c);
}

// Narkowicz's fit of the ACES filmic curve. It reaches 1 at about 11 and the input is clamped at
// 64 first: at 1e30 its x^2 terms overflow and inf / inf is NaN.
float acesFilmic(float x) {
    const float c = clamp(x, 0.0, 64.0);
    return clamp(c * (2.51 * c + 0.03) / (c * (2.43 * c + 0.59) + 0.14), 0.0, 1.0);
}

// Hill's fit of the ACES reference rendering transform and sRGB output transform (RRT + ODT, ACES
// 1.0), colour included: a matrix into the ACES rendering primaries (AP1) with the RRT's
// desaturation, one rational curve per channel for both tone scales, and a matrix back to linear
// sRGB with the ODT's desaturation. Unlike acesFilmic, which maps each sRGB channel alone, a bright
// saturated colour goes toward white as it does in the reference. The input is divided by 0.6, the
// exposure acesFilmic states it has built in, so that a scene's exposure means about the same with
// either (acesFilmic runs a little brighter). It is capped at 6000
// (rendering-space values up to 10^4, where the curve is within 4e-5 of its limit, a hundredth of
// an 8-bit step): at 1e30 the squares overflow and inf / inf is NaN.
vec3 acesFitted(vec3 colour) {
    const mat3 toRendering = mat3(0.59719, 0.07600, 0.02840, 0.35458, 0.90834, 0.13383, 0.04823, 0.01566, 0.83777);
    const mat3 toDisplay = mat3(1.60475, -0.10208, -0.00327, -0.53108, 1.10813, -0.07276, -0.07367, -0.00605, 1.07602);
    const vec3 v = toRendering * (clamp(colour, vec3(0.0), vec3(6000.0)) / 0.6);
    const vec3 curve = (v * (v + 0.0245786) - 0.000090537) / (v * (0.983729 * v + 0.4329510) + 0.238081);
    return clamp(toDisplay * curve, vec3(0.0), vec3(1.0));
}

// Khronos PBR Neutral: colours below 0.76 pass unchanged (after a small black offset); above, the
// peak channel is compressed toward 1 and the colour desaturated toward white as it approaches.
// The input is capped at 1e30 like Reinhard's; the compression's denominator is at least 0.24.
vec3 pbrNeutral(vec3 colour) {
    const float kStart = 0.8 - 0.04, kDesaturation = 0.15;
    vec3 c = clamp(colour, vec3(0.0), vec3(1e30));
    const float x = min(c.r, min(c.g, c.b));
    c -= x < 0.08 ? x - 6.25 * x * x : 0.04;
    const float peak = max(c.r, max(c.g, c.b));
    if (peak < kStart) return max(c, vec3(0.0));
    const float d = 1.0 - kStart;
    const float newPeak = 1.0 - d * d / (peak + d - kStart);
    c *= newPeak / peak;
    const float g = 1.0 - 1.0 / (kDesaturation * (peak - newPeak) + 1.0);
    return clamp(mix(c, vec3(newPeak), g), vec3(0.0), vec3(1.0));
}
//< colour

#endif
