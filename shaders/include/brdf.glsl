// Chapter 10's shading functions: Cook-Torrance with the GGX distribution, Smith-Schlick-GGX
// geometry and Fresnel-Schlick, and Lambert diffuse. The renderer and the numerics harness
// (tests/numerics) compile this one file. Every guard below keeps a hard input finite; the doc
// (docs/numerics.md) shows what each one prevents.
#ifndef VKT_BRDF_GLSL
#define VKT_BRDF_GLSL

// The model's variants (chapter 10's --geometry and --fresnel, measured in docs/accuracy-cost.md):
// an includer may define these as specialization constants before including this file.
#ifndef BRDF_GEOMETRY
#define BRDF_GEOMETRY 0u // 0 Smith-Schlick-GGX, 1 Smith GGX separable, 2 Smith GGX height-correlated
#endif
#ifndef BRDF_FRESNEL
#define BRDF_FRESNEL 0u // 0 Schlick, 1 the exact Fresnel equations of a dielectric with that F0
#endif

//> brdf
const float kPi = 3.14159265358979;
// Perceptual roughness below this makes the GGX peak (1 / (pi alpha^2)) overflow fp16 and turns
// a point light's highlight into a single-pixel spike; 0.045 is the floor glTF viewers use.
const float kMinPerceptualRoughness = 0.045;
// N.V is clamped away from 0: at exactly grazing view the specular term is 0/0.
const float kMinNdotV = 1e-4;
// A point light closer than this is treated as at this distance: 1/d^2 is unbounded at 0.
const float kMinLightDistance = 0.01;

// v normalized, or `fallback` when v is (nearly) zero: normalize(0) is NaN.
vec3 safeNormalize(vec3 v, vec3 fallback) {
    const float lengthSquared = dot(v, v);
    return lengthSquared > 1e-30 ? v * inversesqrt(lengthSquared) : fallback;
}

// The GGX (Trowbridge-Reitz) normal distribution; alpha = perceptual roughness squared.
float distributionGgx(float NdotH, float alpha) {
    const float a2 = alpha * alpha;
    // d = N.H^2 (a2 - 1) + 1, in [a2, 1]. Written that way it cancels catastrophically near the
    // peak (N.H -> 1) at low roughness: 1 - N.H^2 is formed as (1 - N.H)(1 + N.H), which is exact
    // to rounding because 1 - N.H is (Sterbenz), and a2 N.H^2 is added to it.
    const float d = a2 * (NdotH * NdotH) + (1.0 - NdotH) * (1.0 + NdotH);
    return a2 / (kPi * d * d);
}

// Smith's separable geometry term with Schlick's GGX approximation for a given k.
float geometrySmithK(float NdotV, float NdotL, float k) {
    return (NdotV / (NdotV * (1.0 - k) + k)) * (NdotL / (NdotL * (1.0 - k) + k));
}
// For analytic lights k = (r + 1)^2 / 8 (r: perceptual roughness); image-based lighting uses
// k = r^2 / 2 (ibl.comp).
float geometrySmith(float NdotV, float NdotL, float roughness) {
    return geometrySmithK(NdotV, NdotL, (roughness + 1.0) * (roughness + 1.0) / 8.0);
}

// Schlick's Fresnel. The base of the fifth power is clamped: V.H can exceed 1 by rounding, and a
// negative base to the power 5 is negative reflectance.
vec3 fresnelSchlick(vec3 F0, float VdotH) {
    const float base = clamp(1.0 - VdotH, 0.0, 1.0);
    const float b2 = base * base;
    return F0 + (1.0 - F0) * (b2 * b2 * base);
}

//> brdf-variants
// Smith's masking-shadowing for GGX without Schlick's approximation (Walter et al. 2007): the
// separable form G1(v) G1(l), and the height-correlated form 1 / (1 + Lambda(v) + Lambda(l))
// (Heitz 2014), which accounts for a facet hidden from the light being likelier hidden from the
// viewer too. N.V and N.L arrive clamped to [1e-4, 1].
float geometryVariant(float NdotV, float NdotL, float roughness) {
    const float a2 = roughness * roughness * roughness * roughness; // alpha^2
    if (BRDF_GEOMETRY == 1u) {
        const float gv = 2.0 * NdotV / (NdotV + sqrt(a2 + (1.0 - a2) * NdotV * NdotV));
        const float gl = 2.0 * NdotL / (NdotL + sqrt(a2 + (1.0 - a2) * NdotL * NdotL));
        return gv * gl;
    }
    if (BRDF_GEOMETRY == 2u) {
        const float lv = 0.5 * (sqrt(1.0 + a2 * (1.0 / (NdotV * NdotV) - 1.0)) - 1.0);
        const float ll = 0.5 * (sqrt(1.0 + a2 * (1.0 / (NdotL * NdotL) - 1.0)) - 1.0);
        return 1.0 / (1.0 + lv + ll);
    }
    return geometrySmith(NdotV, NdotL, roughness);
}

// Fresnel reflectance without Schlick's approximation: the unpolarized Fresnel equations of a
// dielectric whose refractive index gives reflectance F0 at normal incidence,
// eta = (1 + sqrt(F0)) / (1 - sqrt(F0)) per channel (F0 is held below 1 so that eta is finite).
vec3 fresnelVariant(vec3 F0, float VdotH) {
    if (BRDF_FRESNEL == 0u) return fresnelSchlick(F0, VdotH);
    const float c = clamp(VdotH, 0.0, 1.0);
    const vec3 root = sqrt(clamp(F0, vec3(0.0), vec3(0.9999)));
    const vec3 eta = (1.0 + root) / (1.0 - root);
    const vec3 g = sqrt(eta * eta - 1.0 + c * c); // eta >= 1: never negative under the root
    const vec3 a = (g - c) / (g + c);
    const vec3 b = (c * (g + c) - 1.0) / (c * (g - c) + 1.0);
    return 0.5 * a * a * (1.0 + b * b);
}
//< brdf-variants

// Inverse-square falloff with a distance floor.
float inverseSquare(float distance) {
    const float d = max(distance, kMinLightDistance);
    return 1.0 / (d * d);
}

// The specular lobe without Fresnel: D * G / (4 N.V N.L), with N.V and roughness guarded.
float specularGgx(float NdotV, float NdotL, float NdotH, float perceptualRoughness) {
    const float roughness = clamp(perceptualRoughness, kMinPerceptualRoughness, 1.0);
    const float nv = clamp(NdotV, kMinNdotV, 1.0);
    const float nl = clamp(NdotL, kMinNdotV, 1.0);
    return distributionGgx(clamp(NdotH, 0.0, 1.0), roughness * roughness) * geometryVariant(nv, nl, roughness) /
           (4.0 * nv * nl);
}

// The reflected radiance per unit incoming radiance from direction L: (diffuse + specular) * N.L.
// N, V, L need not be normalized; a zero vector gives a defined result, never NaN.
vec3 cookTorrance(vec3 N, vec3 V, vec3 L, vec3 baseColour, float metallic, float perceptualRoughness) {
    const vec3 n = safeNormalize(N, vec3(0.0, 0.0, 1.0));
    const vec3 v = safeNormalize(V, n);
    const vec3 l = safeNormalize(L, n);
    const vec3 h = safeNormalize(v + l, n); // L = -V: no half vector; any unit vector is as good
    const float NdotL = clamp(dot(n, l), 0.0, 1.0);
    if (NdotL == 0.0) return vec3(0.0); // light below the surface
    const float VdotH = clamp(dot(v, h), 0.0, 1.0);
    const vec3 F0 = mix(vec3(0.04), baseColour, metallic);
    const vec3 F = fresnelVariant(F0, VdotH);
    const vec3 specular = F * specularGgx(dot(n, v), NdotL, dot(n, h), perceptualRoughness);
    const vec3 diffuse = (1.0 - F) * (1.0 - metallic) * baseColour / kPi;
    return (diffuse + specular) * NdotL;
}
//< brdf

#endif
