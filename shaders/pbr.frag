#version 450
#extension GL_GOOGLE_include_directive : require
#ifdef PBR_HALF // pbr_half.frag.spv (--shading-precision fp16): the lights' BRDF in float16_t
#extension GL_EXT_shader_explicit_arithmetic_types_float16 : require
#define BRDF_HALF
#endif
//> shader
// Chapter 10: metallic-roughness materials lit by point, spot and directional lights, an ambient
// term or an environment light (split-sum image-based lighting), and emission. The shading
// functions are brdf.glsl's, the ones the numerics harness tests.
#include "shared.h"
// The model's variants (--geometry, --fresnel), read by include/brdf.glsl.
layout(constant_id = 12) const uint GEOMETRY = 0u;
layout(constant_id = 13) const uint FRESNEL = 0u;
#define BRDF_GEOMETRY GEOMETRY
#define BRDF_FRESNEL FRESNEL
#include "include/brdf.glsl"
#include "include/brdf_guide.glsl"
#include "include/environment.glsl"

// Fixed when the pipeline is created (--show, --brdf): what to output, and whose shading.
// VIEW: 0 the shaded colour; 1 base colour; 2 shading normal; 3 metallic (blue) and roughness
// (green); 4 diffuse alone; 5 specular alone; 6 D, 7 G, 8 F (red channel) of the first light.
layout(constant_id = 0) const uint VIEW = 0u;
// The guide's unguarded functions instead of brdf.glsl's, to show what the guards prevent.
layout(constant_id = 1) const bool GUIDE_BRDF = false;

//> features
// Effects on demand (effects.hpp): the features of this draw, fixed per pipeline variant, so
// that light loops have constant trip counts and an absent feature is code the compiler removes.
// UBER (--uber): one pipeline for every draw, each feature read from the uniforms instead.
layout(constant_id = 2) const bool UBER = true;
layout(constant_id = 3) const uint POINT_LIGHTS = 0u;
layout(constant_id = 4) const uint SPOT_LIGHTS = 0u;
layout(constant_id = 5) const uint DIRECTIONAL_LIGHTS = 0u;
layout(constant_id = 6) const bool ENVIRONMENT = false;
layout(constant_id = 7) const bool AMBIENT = false;
layout(constant_id = 8) const uint TEXTURES = 0u; // kTex* bits
layout(constant_id = 9) const uint ALPHA_MODE = 0u; // 0 opaque, 1 mask, 2 blend
layout(constant_id = 10) const bool EMISSIVE = false;
layout(constant_id = 11) const bool DOUBLE_SIDED = false;
//< features

layout(set = 0, binding = 0) uniform Frame { PbrFrame frame; };
layout(std430, set = 0, binding = 1) readonly buffer Lights { GpuLight lights[]; };
layout(set = 0, binding = 2) uniform sampler2D irradianceMap; // equirect: mean radiance around a normal
layout(set = 0, binding = 3) uniform sampler2D prefilteredMap; // equirect, one mip level per roughness
layout(set = 0, binding = 4) uniform sampler2D brdfLut;        // (N.V, roughness) -> (scale, bias) of F0

layout(set = 1, binding = 0) uniform sampler2D baseColourMap;        // sRGB
layout(set = 1, binding = 1) uniform sampler2D metallicRoughnessMap; // linear: G roughness, B metallic
layout(set = 1, binding = 2) uniform sampler2D normalMap;            // linear, tangent space
layout(set = 1, binding = 3) uniform sampler2D occlusionMap;         // linear: R
layout(set = 1, binding = 4) uniform sampler2D emissiveMap;          // sRGB

layout(push_constant) uniform Push { PbrPush push; };

// pbr_sample.frag.spv (--sample-inputs): the inputs decorated Sample, so that with MSAA the shader
// runs once per covered sample and each input is interpolated at that sample's own position.
#ifdef PBR_SAMPLE_INPUTS
#define INTERPOLATED sample in
#else
#define INTERPOLATED in
#endif
layout(location = 0) INTERPOLATED vec3 worldPosition;
layout(location = 1) INTERPOLATED vec3 normal;
layout(location = 2) INTERPOLATED vec2 uv;
layout(location = 3) INTERPOLATED vec4 tangent;
layout(location = 0) out vec4 outColour;

//> feature-queries
// Lights are sorted by type: points, then spots, then directional ones.
uint pointLights() { return UBER ? frame.counts.x : POINT_LIGHTS; }
uint spotLights() { return UBER ? frame.counts.y : SPOT_LIGHTS; }
uint directionalLights() { return UBER ? frame.counts.z : DIRECTIONAL_LIGHTS; }
bool has(uint bit) { return UBER ? (push.flags.x & bit) != 0u : (TEXTURES & bit) != 0u; }
bool environmentLight() { return UBER ? frame.environment.x > 0.0 : ENVIRONMENT; }
bool ambientLight() { return UBER || AMBIENT; } // uber adds the ambient colour, zero or not
bool alphaMask() { return UBER ? push.flags.y == 1u : ALPHA_MODE == 1u; }
bool emissive() { return UBER || EMISSIVE; }
bool doubleSided() { return UBER ? push.flags.z != 0u : DOUBLE_SIDED; }
//< feature-queries
//< shader

//> normal
// The shading normal: the interpolated one (flipped for the back of a double-sided surface), or
// the normal map's, rotated from tangent space by the tangent frame. Each step guards the zero
// vector a degenerate triangle or a collapsed UV mapping produces. The vertex shader hands over
// unit vectors, so what arrives here is finite and at most 1 long: normalizeFinite is enough.
// So it is for the map's normal: a texel in [-1, 1] with x and y scaled by the material's normal
// scale (at most 10 in size, kNormalScaleRange), turned by a frame of unit vectors, is at most
// 10 + 10 + 1 long.
vec3 shadingNormal() {
    vec3 n = normalizeFinite(normal, vec3(0.0, 1.0, 0.0));
    if (doubleSided() && !gl_FrontFacing) n = -n;
    if (!has(kTexNormal)) return n;
    vec3 mapped = texture(normalMap, uv).xyz * 2.0 - 1.0;
    mapped.xy *= push.material.z;
    // Gram-Schmidt: the interpolated tangent is no longer perpendicular to the interpolated normal.
    const vec3 t = normalizeFinite(tangent.xyz - n * dot(n, tangent.xyz), vec3(0.0));
    if (dot(t, t) == 0.0) return n; // no usable tangent (collapsed UVs): the map cannot be applied
    const vec3 b = cross(n, t) * (tangent.w < 0.0 ? -1.0 : 1.0);
    return normalizeFinite(mat3(t, b, n) * mapped, n);
}
//< normal

//> lights
// The irradiance light i delivers on a surface facing it, arriving along L (unit, towards the
// light): a point light's intensity over the distance squared, a sun's irradiance as it is.
vec3 incoming(GpuLight light, uint type, vec3 position, out vec3 L) {
    if (type == 2u) { // directional: parallel rays, no falloff
        L = -light.direction.xyz; // nan-safe in [-1, 1]: the scene's unit direction (scene.cpp)
        return light.emission.rgb;
    }
    // Finite and shorter than 2^63: the scene holds lights within 10^6 of the origin, and pbr.vert
    // each coordinate of a surface point within 10^17. The offset's inverse length is taken of at
    // least 1e-30, so that an offset too short to have a direction (a light on the surface) gives
    // an L shorter than 1 (zero for a light exactly there), whose N.L scales that light down with
    // it: one max, where a fallback direction would cost a test and a select per light.
    const vec3 toLight = light.position.xyz - position;
    const float squared = dot(toLight, toLight);
    L = toLight * inversesqrt(max(squared, 1e-30)); // nan-safe in [-1, 1]: that finite offset over at least its length
    vec3 irradiance = light.emission.rgb * inverseSquare(sqrt(squared));
    if (type == 1u) { // spot: full inside the inner cone, smoothly to 0 at the outer
        // nan-safe: the scene's unit direction, and cone = (cos outer, 1 / max(cos inner - cos outer, 1e-4))
        const float t = clamp((dot(-L, light.direction.xyz) - light.cone.x) * light.cone.y, 0.0, 1.0);
        irradiance *= t * t;
    }
    return irradiance;
}
//< lights

//> main
void main() {
    //> main-material
    vec4 base = push.baseColour;
    if (has(kTexBaseColour)) base *= texture(baseColourMap, uv);
    if (alphaMask() && base.a < push.material.y) discard;
    float roughness = push.material.x, metallic = push.emissiveMetallic.w;
    if (has(kTexMetallicRoughness)) {
        const vec4 mr = texture(metallicRoughnessMap, uv);
        roughness *= mr.g;
        metallic *= mr.b;
    }
    const float occlusion = has(kTexOcclusion) ? mix(1.0, texture(occlusionMap, uv).r, push.material.w) : 1.0;
    vec3 emitted = emissive() ? push.emissiveMetallic.rgb : vec3(0.0);
    if (has(kTexEmissive)) emitted *= texture(emissiveMap, uv).rgb;
    //< main-material

    if (GUIDE_BRDF) { // the guide's code: no roughness floor, no guard on a normalization (brdf_guide.glsl)
        vec3 c = emitted + frame.ambient.rgb * base.rgb * occlusion;
        for (uint i = 0u; i < frame.counts.x + frame.counts.y + frame.counts.z; ++i) {
            const GpuLight light = lights[i];
            const bool directional = uint(light.position.w) == 2u;
            // A directional light: its direction, with no falloff (attenuation coefficients 1, 0, 0).
            const vec3 toLight = directional ? -light.direction.xyz : light.position.xyz - worldPosition;
            c += guidePointLight(normal, frame.cameraPosition.xyz - worldPosition, toLight, base.rgb, metallic, roughness,
                                 directional ? vec3(1.0, 0.0, 0.0) : vec3(0.0, 0.0, 1.0)) *
                 light.emission.rgb;
        }
        outColour = vec4(c, base.a);
        return;
    }
    // nan-safe in [-1, 1]: unit vectors of normalizeFinite and safeNormalize (or their fallbacks, unit too)
    const vec3 N = shadingNormal();
    //> guards-once
    // cookTorrance's guards on what every light shares, once per fragment instead of once per
    // light: N is a unit vector already, V is made one below, and the base colour and metallic are
    // clamped to [0, 1] (the loop below then calls cookTorranceUnit, which guards only what depends
    // on the light). They need no test for NaN: each is a factor every reader of materials (the
    // scene file's, OBJ's, glTF's) holds to [0, 1] times a read of an 8-bit UNORM or sRGB texture,
    // which is in [0, 1] by the format's conversion (the roughness too); and the vertex shader
    // hands over a position with each coordinate held within 10^17. A test here, measured on an
    // H100, was most of what the guards cost in the default scene
    // (bench/results/2026-12-24-h100-guards/).
    // nan-safe: the parser's [0, 1] factors times 8-bit texture reads
    const vec3 albedo = clamp(base.rgb, vec3(0.0), vec3(1.0));
    const float metal = clamp(metallic, 0.0, 1.0); // nan-safe: the parser's [0, 1] factor times an 8-bit texture read
    // The eye is within 10^8 of the origin (the scene parser's 10^6, and the orbit camera's reach),
    // each coordinate of the point within 10^17 (pbr.vert).
    // nan-safe in [-1, 1]: a unit vector of normalizeFinite, or N
    const vec3 V = normalizeFinite(frame.cameraPosition.xyz - worldPosition, N);
    //< guards-once
    if (VIEW == 1u || VIEW == 2u || VIEW == 3u) {
        outColour = vec4(VIEW == 1u ? base.rgb : VIEW == 2u ? N * 0.5 + 0.5 : vec3(0.0, roughness, metallic), 1.0);
        return;
    }
    // pbr_precise.frag.spv (--precise): the sum over the lights with every operation that feeds it
    // evaluated as written (SPIR-V NoContraction): no multiply and add fused into one rounding.
#ifdef PBR_PRECISE
    precise vec3 colour = emitted;
#else
    vec3 colour = emitted;
#endif
    //> light-loop
    const uint points = pointLights(), spots = spotLights(), lightCount = points + spots + directionalLights();
    for (uint i = 0u; i < lightCount; ++i) {
        vec3 L;
        // E_i of the sum: the irradiance light i delivers to a surface facing it (not a radiance).
        const vec3 irradiance = incoming(lights[i], i < points ? 0u : i < points + spots ? 1u : 2u, worldPosition, L);
        if (VIEW == 0u) {
#ifdef PBR_HALF
            colour += vec3(cookTorranceUnit(f16vec3(N), f16vec3(V), f16vec3(L), f16vec3(albedo), float16_t(metal),
                                            float16_t(roughness))) * irradiance;
#else
            colour += cookTorranceUnit(N, V, L, albedo, metal, roughness) * irradiance;
#endif
            continue;
        }
        //< light-loop
        // One term alone, from the same functions cookTorrance uses.
        const vec3 h = safeNormalize(V + L, N), nxh = cross(N, h); // nan-safe in [-1, 1]: as N
        const float NdotL = clamp(dot(N, L), 0.0, 1.0), VdotH = clamp(dot(V, h), 0.0, 1.0);
        const float r = clamp(roughness, kMinPerceptualRoughness, 1.0); // nan-safe: as the metallic above
        const vec3 F = fresnelSchlick(mix(vec3(0.04), albedo, metal), VdotH);
        if (VIEW == 4u) colour += (1.0 - F) * (1.0 - metal) * albedo / kPi * NdotL * irradiance;
        if (VIEW == 5u)
            colour += F * specularGgxSine(dot(N, V), NdotL, dot(N, h), dot(nxh, nxh), roughness) * NdotL * irradiance;
        if (i == 0u && VIEW == 6u) colour = vec3(distributionGgxSine(dot(N, h), dot(nxh, nxh), r * r), 0.0, 0.0);
        if (i == 0u && VIEW == 7u) colour = vec3(geometrySmith(clamp(dot(N, V), kMinNdotV, 1.0), max(NdotL, kMinNdotV), r), 0.0, 0.0);
        if (i == 0u && VIEW == 8u) colour = vec3(F.r, 0.0, 0.0);
    }
    if (VIEW != 0u) {
        outColour = vec4(colour, 1.0);
        return;
    }

    if (environmentLight()) {
        // Split sum: diffuse from the irradiance map; specular from the prefiltered level of this
        // roughness, scaled and biased per F0 by the BRDF table.
        const float NdotV = clamp(dot(N, V), kMinNdotV, 1.0);
        const float r = clamp(roughness, kMinPerceptualRoughness, 1.0); // nan-safe: as the metallic above
        const vec3 F0 = mix(vec3(0.04), albedo, metal);
        const vec3 F = fresnelSchlick(F0, NdotV);
        const vec2 ab = texture(brdfLut, vec2(NdotV, r)).xy;
        const vec3 R = reflect(-V, N);
        const vec3 prefiltered = textureLod(prefilteredMap, equirectUv(R), r * (frame.environment.y - 1.0)).rgb;
        const vec3 diffuse = texture(irradianceMap, equirectUv(N)).rgb * albedo * (1.0 - F) * (1.0 - metal);
        colour += (diffuse + prefiltered * (F0 * ab.x + ab.y)) * occlusion;
    } else if (ambientLight()) {
        colour += frame.ambient.rgb * albedo * occlusion;
    }
    // An RGBA16F target may store anything above 65504 as infinity (or as 65504: the conversion
    // may round either way; a sun-strength light on a white surface gets there): clamp to what the
    // target holds. min() of a NaN is undefined (a device
    // may return the limit), so a colour that is not a finite number, which an environment texel
    // that overflowed can make, passes as it is, for the tone map to paint magenta.
    const float limit = frame.environment.z; // nan-safe: the renderer's hdrMax_, 65504 or 3e38 (renderer.cpp)
    outColour = vec4(allFinite(colour) ? min(colour, vec3(limit)) : colour, base.a);
}
//< main
