// Chapter 10's colour functions: exposure and tone mapping from linear HDR to [0, 1], and the sRGB
// transfer functions. The renderer and the numerics harness (tests/numerics) compile this file.
// Each takes any float and returns a finite value in [0, 1]: negatives, denormals and 1e30, and
// NaN and the infinities too, which count as 0 and as the largest float of their sign (finiteOr,
// finite.glsl: a compiler may assume that no value is NaN, so `x > 0.0 ? x : 0.0` is no guard).
#ifndef VKT_COLOUR_GLSL
#define VKT_COLOUR_GLSL
#include "finite.glsl"

//> colour
//> srgb
// IEC 61966-2-1: linear [0, 1] to the sRGB encoding.
float srgbEncode(float linear) {
    const float c = clamp(finiteOr(linear, 0.0), 0.0, 1.0);
    return c <= 0.0031308 ? 12.92 * c : 1.055 * pow(c, 1.0 / 2.4) - 0.055;
}

// The inverse: sRGB-encoded [0, 1] to linear. (Decoding with pow(c, 2.2) is off by up to 0.0085,
// and near black by a factor of about 20: at c = 0.01 it gives 4.0e-5 instead of 7.7e-4, because
// the curve is a line there, not a power.)
float srgbDecode(float encoded) {
    const float c = clamp(finiteOr(encoded, 0.0), 0.0, 1.0);
    return c <= 0.04045 ? c / 12.92 : pow((c + 0.055) / 1.055, 2.4);
}
//< srgb

//> reinhard-aces
// Reinhard: x / (1 + x), never above 1. Negative input (none is physical) maps to 0. The input is
// capped at 1e30: the precision rules bound x / y only for |y| up to 2^126, and an implementation
// that divides by multiplying with 1/y gets 0 for y = 3.4e38 (the H100 does). The quotient is
// capped at 1: a division may be 2.5 ULP off, and x / (1 + x) of a large x rounds to 1 or just
// above it (1.00000012 on the H200, from 2e8 up).
float reinhard(float x) {
    const float c = clamp(finiteOr(x, 0.0), 0.0, 1e30);
    return min(c / (1.0 + c), 1.0);
}

// Narkowicz's fit of the ACES filmic curve. It reaches 1 at about 7.24 (and is clamped there); the
// input is clamped at 64 first: at 1e30 its x^2 terms overflow and inf / inf is NaN.
float acesFilmic(float x) {
    const float c = clamp(finiteOr(x, 0.0), 0.0, 64.0);
    return clamp(c * (2.51 * c + 0.03) / (c * (2.43 * c + 0.59) + 0.14), 0.0, 1.0);
}
//< reinhard-aces

//> aces-exposed
// The input of both ACES operators below: divided by 0.6, since acesFilmic's data was pre-exposed
// (its author: multiply its input by 0.6 for the original curve), so that a scene's exposure means
// about the same with each (acesFilmic runs a little brighter), and capped at 6000: at 1e30 their
// squares overflow and inf / inf is NaN.
vec3 acesExposed(vec3 colour) {
    return clamp(finiteOr(colour, 0.0), vec3(0.0), vec3(6000.0)) / 0.6;
}
//< aces-exposed

// Hill's fit of the ACES reference rendering transform and sRGB output transform (RRT + ODT, ACES
// 1.0), colour included: a matrix into the ACES rendering primaries (AP1) with the RRT's
// desaturation, one rational curve per channel for both tone scales, and a matrix back to linear
// sRGB with the ODT's desaturation. Unlike acesFilmic, which maps each sRGB channel alone, a bright
// saturated colour goes toward white as it does in the reference. The cap of acesExposed keeps
// rendering-space values below 10^4, where the curve is within 4e-5 of its limit, a hundredth of
// an 8-bit step.
vec3 acesFitted(vec3 colour) {
    const mat3 toRendering = mat3(0.59719, 0.07600, 0.02840, 0.35458, 0.90834, 0.13383, 0.04823, 0.01566, 0.83777);
    const mat3 toDisplay = mat3(1.60475, -0.10208, -0.00327, -0.53108, 1.10813, -0.07276, -0.07367, -0.00605, 1.07602);
    const vec3 v = toRendering * acesExposed(colour);
    const vec3 curve = (v * (v + 0.0245786) - 0.000090537) / (v * (0.983729 * v + 0.4329510) + 0.238081);
    return clamp(toDisplay * curve, vec3(0.0), vec3(1.0));
}

// The ACES 1.0 transforms themselves, not a fit: the reference rendering transform (RRT) and the
// sRGB output transform (100 nits, dim surround), as the Academy defines them, in float. The
// matrices were computed from the primaries (Rec. 709, ACES AP0 and AP1) with a Bradford
// adaptation between D65 and ACES's D60; tests/pbr/tonemap_reference.cpp computes them again in
// double and holds this function's image to within one 8-bit step of its own. The input is
// acesExposed's, like acesFitted's (the double transforms have no cap, and the test under a sun
// finds no step of difference from it). The output is linear, for the same sRGB encoding as the others (the ODT's own
// monitor curve differs from it by less than 10^-4 below code value 0.04).
float acesToneScale(float x, const float coefs[20], const int knots, const vec3 logX, const vec2 logY,
                    const vec2 slope) {
    // In log10-log10: a quadratic B-spline over `knots` evenly spaced knots between the low and
    // middle points (coefs[0..knots+1]) and between the middle and high points (coefs[10..]).
    const float lx = log2(max(x, 5.96046448e-8)) * 0.30102999566;
    float ly;
    if (lx <= logX.x) {
        ly = logY.x + slope.x * (lx - logX.x);
    } else if (lx >= logX.z) {
        ly = logY.y + slope.y * (lx - logX.z);
    } else {
        const bool lower = lx < logX.y;
        const float coord = float(knots - 1) * (lower ? (lx - logX.x) / (logX.y - logX.x) : (lx - logX.y) / (logX.z - logX.y));
        const int j = min(int(coord), knots - 2), base = lower ? 0 : 10;
        const float t = coord - float(j);
        const float c0 = coefs[base + j], c1 = coefs[base + j + 1], c2 = coefs[base + j + 2];
        ly = 0.5 * (c0 - 2.0 * c1 + c2) * t * t + (c1 - c0) * t + 0.5 * (c0 + c1);
    }
    return exp2(ly * 3.32192809489); // 10^ly
}

vec3 acesReference(vec3 colour) {
    const mat3 rec709ToAces = mat3(0.439632982, 0.089776443, 0.0175411704, 0.382988698, 0.813439429, 0.111546553,
                                   0.17737832, 0.0967841283, 0.870912276);
    const mat3 ap0ToAp1 = mat3(1.45143932, -0.0765537734, 0.00831614843, -0.236510747, 1.1762297, -0.00603244979,
                               -0.214928569, -0.0996759264, 0.997716301);
    const mat3 ap1ToAp0 = mat3(0.695452241, 0.0447945634, -0.00552588256, 0.140678696, 0.859671118, 0.00402521031,
                               0.163869062, 0.0955343182, 1.00150067);
    const mat3 rrtSaturation = mat3(0.970889149, 0.0108891487, 0.0108891487, 0.0269632706, 0.986963271, 0.0269632706,
                                    0.0021475807, 0.0021475807, 0.962147581);
    const mat3 ap1ToXyz = mat3(0.662454181, 0.272228717, -0.00557464949, 0.134004206, 0.674081766, 0.00406073353,
                               0.156187687, 0.0536895174, 1.0103391);
    // The ODT's desaturation, then AP1 to XYZ, D60 to D65 and XYZ to Rec. 709, as one matrix from XYZ.
    const mat3 odtToDisplay = mat3(2.98503302, -0.903018101, 0.0555366886, -1.3784907, 1.82321092, -0.125377213,
                                   -0.461119824, 0.0367216548, 1.06308845);
    const float rrtCoefs[20] = float[20](-4.0, -4.0, -3.1573765773, -0.4852499958, 1.8477324706, 1.8477324706, 0.0, 0.0,
                                         0.0, 0.0, -0.7185482425, 2.0810307172, 3.6681241237, 4.0, 4.0, 4.0, 0.0, 0.0,
                                         0.0, 0.0);
    const float odtCoefs[20] = float[20](-1.6989700043, -1.6989700043, -1.4779, -1.2291, -0.8648, -0.448, 0.00518,
                                         0.4511080334, 0.9113744414, 0.9113744414, 0.5154386965, 0.8470437783, 1.1358,
                                         1.3802, 1.5197, 1.5985, 1.6467, 1.6746091357, 1.6878733390, 1.6878733390);
    vec3 aces = rec709ToAces * acesExposed(colour);

    // RRT. Glow: dark saturated colours lifted, by 5% at most below a luminance proxy of 0.08.
    const float hi = max(aces.r, max(aces.g, aces.b)), lo = min(aces.r, min(aces.g, aces.b));
    const float saturation = (max(hi, 1e-10) - max(lo, 1e-10)) / max(hi, 1e-2);
    const float chroma = sqrt(max(0.0, aces.b * (aces.b - aces.g) + aces.g * (aces.g - aces.r) + aces.r * (aces.r - aces.b)));
    const float yc = (aces.r + aces.g + aces.b + 1.75 * chroma) / 3.0;
    const float sx = (saturation - 0.4) / 0.2, st = max(1.0 - abs(sx * 0.5), 0.0);
    const float gain = 0.05 * (1.0 + sign(sx) * (1.0 - st * st)) * 0.5;
    aces *= 1.0 + (yc <= 0.08 * 2.0 / 3.0 ? gain : yc >= 0.16 ? 0.0 : gain * (0.08 / yc - 0.5));
    // Red modifier: saturated reds (hue within 67.5 degrees of red) pulled toward 0.03, by 18% at most.
    // atan(y, x) is undefined where both are 0: for grey, and where a device flushes denormals,
    // for channels that differ only below 2^-126. The test is on y and x themselves, not on the
    // channels, so that it holds however they round; with no hue there is no saturation to pull.
    const float hueY = 1.7320508 * (aces.g - aces.b), hueX = 2.0 * aces.r - aces.g - aces.b;
    if (hueY != 0.0 || hueX != 0.0) {
        // nan-safe in [-181, 181]: atan of a y and an x that are not both 0 (the test above), in degrees
        const float hue = degrees(atan(hueY, hueX));
        if (abs(hue) < 67.5) { // a uniform cubic B-spline over five knots 33.75 degrees apart, peak 1
            const float coord = (hue + 67.5) / 33.75;
            const int j = min(int(coord), 3);
            const float t = coord - float(j);
            const vec4 basis = vec4(t * t * t, (-3.0 * t * t * t + 3.0 * t * t + 3.0 * t + 1.0),
                                    (3.0 * t * t * t - 6.0 * t * t + 4.0), (1.0 - t) * (1.0 - t) * (1.0 - t)) / 6.0;
            aces.r += basis[j] * 1.5 * saturation * (0.03 - aces.r) * (1.0 - 0.82);
        }
    }
    vec3 rgb = rrtSaturation * clamp(ap0ToAp1 * max(aces, vec3(0.0)), vec3(0.0), vec3(65504.0));
    const vec3 rrtLogX = vec3(-5.2601774298564115, -0.744727494896694, 4.673812427054967);
    for (int c = 0; c < 3; ++c) rgb[c] = acesToneScale(rgb[c], rrtCoefs, 4, rrtLogX, vec2(-4.0, 4.0), vec2(0.0));
    const vec3 oces = ap1ToAp0 * rgb;

    // ODT: the 48-nit cinema tone scale, its luminance range to [0, 1], the dim surround's gamma
    // on luminance alone, then the display's primaries.
    rgb = ap0ToAp1 * oces;
    const vec3 odtLogX = vec3(-2.540623618854, 0.68124123735, 3.002476810122917);
    for (int c = 0; c < 3; ++c)
        rgb[c] = (acesToneScale(rgb[c], odtCoefs, 8, odtLogX, vec2(-1.6989700043, 1.6812412374), vec2(0.0, 0.04)) - 0.02) /
                 (48.0 - 0.02);
    vec3 xyz = ap1ToXyz * rgb;
    const float sum = xyz.x + xyz.y + xyz.z;
    const vec2 xy = xyz.xy / (sum == 0.0 ? 1e-10 : sum);
    const float Y = pow(max(xyz.y, 0.0), 0.9811);
    xyz = vec3(xy.x * Y, Y * xy.y, (1.0 - xy.x - xy.y) * Y) / max(xy.y, 1e-10);
    return clamp(odtToDisplay * xyz, vec3(0.0), vec3(1.0));
}

// Khronos PBR Neutral: colours below 0.76 pass unchanged (after a small black offset); above, the
// peak channel is compressed toward 1 and the colour desaturated toward white as it approaches.
// The input is capped at 1e30 like Reinhard's; the compression's denominator is at least 0.24.
vec3 pbrNeutral(vec3 colour) {
    const float kStart = 0.8 - 0.04, kDesaturation = 0.15;
    vec3 c = clamp(finiteOr(colour, 0.0), vec3(0.0), vec3(1e30));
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
