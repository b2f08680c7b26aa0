// Chapter 10's shading functions over the type `real` (float or float16_t), with the floors
// BRDF_MIN_ROUGHNESS, BRDF_MIN_NORMAL, BRDF_MIN_SQUARED, BRDF_MAX_F0, BRDF_MAX_EXPONENT, the finiteness tests
// BRDF_IS_FINITE and BRDF_ALL_FINITE, and the saturation BRDF_SATURATE of that
// precision. Included only by brdf.glsl, once per precision (see there); no include guard, and
// the macros it was given are undefined at the end, for the next precision to define again.

// v normalized, or `fallback` when v is zero (normalize(0) is NaN), has no component above a
// denormal (which a device may flush to zero), or has a NaN or infinite component. v is first
// scaled by a power of two, which is exact, so that its largest component lies in [0.5, 1]: its
// squared length then neither overflows (as it would from |v| = 2^64 in float, 2^8 in fp16,
// giving v * 0) nor underflows.
real3 safeNormalize(real3 v, real3 fallback) {
#if !BRDF_GUARDS
    return normalize(v);
#endif
    if (!BRDF_ALL_FINITE(v)) return fallback;
    const real largest = max(abs(v.x), max(abs(v.y), abs(v.z)));
    if (!(largest >= real(BRDF_MIN_NORMAL))) return fallback;
    int exponent;
    frexp(largest, exponent);
    // ldexp may flush its result when the exponent it is given is below the precision's least
    // normal exponent: capped there, the largest component is at most 4 and dot(u, u) at most 48.
    const real3 u = ldexp(v, ivec3(-min(exponent, BRDF_MAX_EXPONENT)));
    return u * inversesqrt(dot(u, u));
}

// v normalized, for a v known to be finite and shorter than 2^63 (2^7 in fp16), so that its
// squared length does not overflow; the fallback where that squared length is below
// BRDF_MIN_SQUARED, too short for the precision to give a direction. Cheaper than safeNormalize,
// which takes any v: what cookTorranceUnit and the renderer's loop over the lights normalize is
// bounded like that (V + L of unit vectors, a light's offset from a surface point the renderer
// has checked).
real3 normalizeFinite(real3 v, real3 fallback) {
#if !BRDF_GUARDS
    return normalize(v);
#endif
    const real squared = dot(v, v);
    return squared >= real(BRDF_MIN_SQUARED) ? v * inversesqrt(squared) : fallback;
}

//> brdf-d
// The GGX (Trowbridge-Reitz) normal distribution; alpha = perceptual roughness squared. It needs
// d = N.H^2 (a2 - 1) + 1 = a2 N.H^2 + (1 - N.H^2), in [a2, 1], and near the peak (N.H -> 1) at low
// roughness that is where precision goes: written the first way it cancels catastrophically, and
// 1 - N.H^2 is only as good as N.H. cookTorrance passes sin^2 of the angle between N and H as
// |N x H|^2, which is accurate to its last bit however small it is; callers with only N.H form it
// as (1 - N.H)(1 + N.H), which is exact to rounding because 1 - N.H is (Sterbenz).
real distributionGgxSine(real NdotH, real sinSquared, real alpha) {
    // Both clamped to what unit vectors give (N.H may round past 1); an H below the surface
    // counts as N.H = 0, sin^2 = 1.
    const real nh = clamp(NdotH, real(0.0), real(1.0));
    const real s2 = NdotH > real(0.0) ? clamp(sinSquared, real(0.0), real(1.0)) : real(1.0);
    const real a2 = alpha * alpha;
    // a2 / (pi d^2) as (a2 / d) / (pi d): a2 / d <= 1, and d is never squared, which in fp16
    // underflows to 0 near the peak (d = a2 = 6.3e-5 there). `precise` (NoContraction) keeps that
    // order: without it a compiler may reassociate the two divisions into a2 / (pi d d), and the
    // H200's did, so that fp16's d d flushed to 0 and D was infinite (docs/numerics.md).
#if BRDF_GUARDS
    // At least a2, which unit vectors give anyway (d = 1 - (1 - a2) N.H^2 >= a2). A half vector
    // shorter than 1, which cookTorranceUnit passes where V + L has no direction, gives less, and
    // without the floor D = 1 / (pi a2 N.H^4) would grow without bound as H shrinks.
    // nan-safe: a2 of a roughness every caller floors and clamps, nh and s2 clamped above
    precise real d = max(a2 * (nh * nh) + s2, a2);
#else
    precise real d = a2 * (nh * nh) + s2;
#endif
    precise real D = (a2 / d) / (real(kPi) * d);
    return BRDF_SATURATE(D);
}
real distributionGgx(real NdotH, real alpha) {
    return distributionGgxSine(NdotH, (real(1.0) - NdotH) * (real(1.0) + NdotH), alpha);
}
//< brdf-d

//> brdf-g
// Smith's separable geometry term with Schlick's GGX approximation for a given k.
real geometrySmithK(real NdotV, real NdotL, real k) {
    return (NdotV / (NdotV * (real(1.0) - k) + k)) * (NdotL / (NdotL * (real(1.0) - k) + k));
}
// For analytic lights k = (r + 1)^2 / 8 (r: perceptual roughness); image-based lighting uses
// k = r^2 / 2 (ibl.comp).
real geometrySmith(real NdotV, real NdotL, real roughness) {
    return geometrySmithK(NdotV, NdotL, (roughness + real(1.0)) * (roughness + real(1.0)) / real(8.0));
}
//< brdf-g

//> brdf-f
// Schlick's Fresnel. The base of the fifth power is clamped: V.H can exceed 1 by rounding, and a
// negative base to the power 5 is negative reflectance.
real3 fresnelSchlick(real3 F0, real VdotH) {
    const real base = clamp(real(1.0) - VdotH, real(0.0), real(1.0));
    const real b2 = base * base;
    return F0 + (real(1.0) - F0) * (b2 * b2 * base);
}
//< brdf-f

//> brdf-variants
// The visibility term V = G / (4 N.V N.L), which is what the specular lobe multiplies D by.
// Each form below is G / (4 N.V N.L) with the division by N.V N.L cancelled algebraically, so no
// denominator gets smaller than roughness allows (4 N.V N.L is 4e-8 at the N.V floor: a denormal
// in fp16, and 0 where denormals are flushed).
// - Smith-Schlick-GGX: G1(x) = x / (x (1 - k) + k), so V = 1 / (4 (N.V (1 - k) + k)(N.L (1 - k) + k)).
// - Smith GGX (Walter et al. 2007), separable: G1(x) = 2x / (x + sqrt(a2 + (1 - a2) x^2)), so
//   V = 1 / ((N.V + sqrt(a2 + (1 - a2) N.V^2)) (N.L + sqrt(a2 + (1 - a2) N.L^2))).
// - Smith GGX height-correlated (Heitz 2014): G = 1 / (1 + Lambda(v) + Lambda(l)), which accounts
//   for a facet hidden from the light being likelier hidden from the viewer too, so
//   V = 0.5 / (N.L sqrt(N.V^2 (1 - a2) + a2) + N.V sqrt(N.L^2 (1 - a2) + a2)).
// N.V and N.L arrive clamped to [1e-4, 1].
real visibilityVariant(real NdotV, real NdotL, real roughness) {
    const real a2 = roughness * roughness * roughness * roughness; // alpha^2
    if (BRDF_GEOMETRY == 1u) {
        const real sv = sqrt(a2 + (real(1.0) - a2) * NdotV * NdotV);
        const real sl = sqrt(a2 + (real(1.0) - a2) * NdotL * NdotL);
        return BRDF_SATURATE(real(1.0) / ((NdotV + sv) * (NdotL + sl)));
    }
    if (BRDF_GEOMETRY == 2u) {
        const real sv = sqrt(NdotV * NdotV * (real(1.0) - a2) + a2);
        const real sl = sqrt(NdotL * NdotL * (real(1.0) - a2) + a2);
        return BRDF_SATURATE(real(0.5) / (NdotL * sv + NdotV * sl));
    }
    const real k = (roughness + real(1.0)) * (roughness + real(1.0)) / real(8.0);
    return real(0.25) / ((NdotV * (real(1.0) - k) + k) * (NdotL * (real(1.0) - k) + k));
}

// Fresnel reflectance without Schlick's approximation: the unpolarized Fresnel equations of a
// dielectric whose refractive index gives reflectance F0 at normal incidence,
// eta = (1 + sqrt(F0)) / (1 - sqrt(F0)) per channel (F0 is held below 1 so that eta is finite).
real3 fresnelVariant(real3 F0, real VdotH) {
    if (BRDF_FRESNEL == 0u) return fresnelSchlick(F0, VdotH);
    const real c = clamp(VdotH, real(0.0), real(1.0));
    const real3 root = sqrt(clamp(F0, real3(0.0), real3(BRDF_MAX_F0)));
    const real3 eta = (real(1.0) + root) / (real(1.0) - root);
    const real3 g = sqrt(eta * eta - real(1.0) + c * c); // eta >= 1: never negative under the root
    const real3 a = (g - c) / (g + c);
    const real3 b = (c * (g + c) - real(1.0)) / (c * (g - c) + real(1.0));
    return real(0.5) * a * a * (real(1.0) + b * b);
}
//< brdf-variants

//> brdf-guarded
// Inverse-square falloff with a distance floor. A NaN or infinite distance gives 0: a light that
// is nowhere, or infinitely far, lights nothing.
real inverseSquare(real distance) {
    if (!BRDF_IS_FINITE(distance)) return real(0.0);
    const real d = max(distance, real(kMinLightDistance));
    return real(1.0) / (d * d);
}

// The specular lobe without Fresnel: D * V, with N.V, N.L and roughness guarded; sinSquared is
// 1 - N.H^2, as distributionGgxSine takes it.
real specularGgxSine(real NdotV, real NdotL, real NdotH, real sinSquared, real perceptualRoughness) {
    const real roughness = clamp(perceptualRoughness, real(BRDF_MIN_ROUGHNESS), real(1.0));
    const real nv = clamp(NdotV, real(kMinNdotV), real(1.0));
    const real nl = clamp(NdotL, real(kMinNdotV), real(1.0));
    return BRDF_SATURATE(distributionGgxSine(NdotH, sinSquared, roughness * roughness) *
                         visibilityVariant(nv, nl, roughness));
}
real specularGgx(real NdotV, real NdotL, real NdotH, real perceptualRoughness) {
    return specularGgxSine(NdotV, NdotL, NdotH, (real(1.0) - NdotH) * (real(1.0) + NdotH), perceptualRoughness);
}
//< brdf-guarded

//> brdf-shade
// What cookTorrance (below) computes once its guards have made the inputs safe: n, v and l unit
// vectors, the base colour and metallic in [0, 1], the roughness finite. A renderer guards what
// every light shares once, and calls this in its loop over the lights.
real3 cookTorranceUnit(real3 n, real3 v, real3 l, real3 base, real metal, real perceptualRoughness) {
    // V + L of unit vectors is at most 2 long. Its inverse length is taken of at least
    // BRDF_MIN_SQUARED, so that where it is too short to have a direction (L = -V) h is shorter
    // than 1, and zero where L = -V exactly: continuous, and one max per light where a fallback
    // direction would cost a test and a select (what that saves is measured in
    // bench/results/2026-12-24-h100-guards/). distributionGgxSine's floor keeps D finite for it.
#if BRDF_GUARDS
    const real3 w = v + l;
    // nan-safe in [-1, 1]: w is the sum of two unit vectors, at most 2 long, over at least its length
    const real3 h = w * inversesqrt(max(dot(w, w), real(BRDF_MIN_SQUARED)));
#else
    const real3 h = normalize(v + l);
#endif
    const real NdotL = clamp(dot(n, l), real(0.0), real(1.0));
    if (NdotL == real(0.0)) return real3(0.0); // light below the surface
    const real VdotH = clamp(dot(v, h), real(0.0), real(1.0));
    const real3 F0 = mix(real3(0.04), base, metal);
    const real3 F = fresnelVariant(F0, VdotH);
    const real3 nxh = cross(n, h); // |N x H|^2 = 1 - N.H^2, without N.H's rounding
    const real3 specular = F * specularGgxSine(dot(n, v), NdotL, dot(n, h), dot(nxh, nxh), perceptualRoughness);
    const real3 diffuse = (real(1.0) - F) * (real(1.0) - metal) * base / real(kPi);
    return (diffuse + specular) * NdotL;
}

// The radiance reflected towards V per unit irradiance from direction L (the irradiance the light
// delivers to a surface facing it): (diffuse + specular) * N.L.
// N, V, L need not be normalized, and a zero vector gives a defined result. The base colour and
// metallic are clamped to [0, 1], the roughness to [floor, 1]. Any NaN or infinite input gives
// black: a direction, colour or parameter that is not a number means nothing to shade with.
real3 cookTorrance(real3 N, real3 V, real3 L, real3 baseColour, real metallic, real perceptualRoughness) {
#if BRDF_GUARDS
    if (!BRDF_ALL_FINITE(N) || !BRDF_ALL_FINITE(V) || !BRDF_ALL_FINITE(L) || !BRDF_ALL_FINITE(baseColour) ||
        !BRDF_IS_FINITE(metallic) || !BRDF_IS_FINITE(perceptualRoughness))
        return real3(0.0);
#endif
    const real3 n = safeNormalize(N, real3(0.0, 0.0, 1.0));
    return cookTorranceUnit(n, safeNormalize(V, n), safeNormalize(L, n), clamp(baseColour, real3(0.0), real3(1.0)),
                            clamp(metallic, real(0.0), real(1.0)), perceptualRoughness);
}
//< brdf-shade

#undef real
#undef real3
#undef BRDF_MIN_ROUGHNESS
#undef BRDF_MIN_NORMAL
#undef BRDF_MAX_EXPONENT
#undef BRDF_IS_FINITE
#undef BRDF_ALL_FINITE
#undef BRDF_MAX_F0
#undef BRDF_SATURATE
#undef BRDF_MIN_SQUARED
