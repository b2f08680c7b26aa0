#version 450
#extension GL_GOOGLE_include_directive : require
// tests/numerics: runs chapter 10's shading functions (and the guide's, for comparison) over a
// grid of hard inputs (MODE 0), the colour functions over any float (MODE 2), or integrates the specular lobe over the hemisphere for a grid of
// (N.V, roughness) cells (MODE 1), writing the results for the C++ double-precision reference.
#include "include/brdf.glsl"
#include "include/brdf_guide.glsl"
#include "include/colour.glsl"

//> shader
layout(local_size_x = 64) in;
layout(constant_id = 0) const int MODE = 0;
layout(constant_id = 1) const int ALBEDO_SAMPLES = 4096;

struct Sample {
    vec4 n, v, l;
    vec4 params; // roughness, metallic, light distance, light intensity
};
layout(std430, binding = 0) readonly buffer Inputs { Sample samples[]; };
layout(std430, binding = 1) writeonly buffer Outputs { vec4 results[]; }; // 2 per sample
layout(push_constant) uniform Push { uint count; } push;

const vec3 kBaseColour = vec3(0.9, 0.5, 0.1);

// The i-th of n points of the Hammersley set in [0, 1)^2.
vec2 hammersley(uint i, uint n) {
    uint bits = bitfieldReverse(i);
    return vec2((float(i) + 0.5) / float(n), float(bits) * 2.3283064365386963e-10);
}

void main() {
    const uint i = gl_GlobalInvocationID.x;
    if (i >= push.count) return;
    const Sample s = samples[i];
    if (MODE == 0) {
        const vec3 ours = cookTorrance(s.n.xyz, s.v.xyz, s.l.xyz, kBaseColour, s.params.y, s.params.x);
        const vec3 guide = guideCookTorrance(s.n.xyz, s.v.xyz, s.l.xyz, kBaseColour, s.params.y, s.params.x);
        results[2 * i] = vec4(ours, ours.g * s.params.w * inverseSquare(s.params.z));
        results[2 * i + 1] = vec4(guide, guide.g * s.params.w * guideAttenuation(s.params.z, vec3(0.0, 0.0, 1.0)));
    } else if (MODE == 2) {
        // The colour functions of one value; the guide's decode (pow(x, 2.2)) beside them.
        const float x = s.params.x;
        results[2 * i] = vec4(srgbEncode(x), srgbDecode(x), reinhard(x), acesFilmic(x));
        results[2 * i + 1] = vec4(pow(x, 2.2), 0.0, 0.0, 0.0);
    } else {
        // Directional albedo of the specular lobe with F = 1: the integral of specular * N.L over the
        // hemisphere, estimated with half vectors drawn from the GGX distribution (pdf of L:
        // D * N.H / (4 V.H)), so that the estimate is accurate at low roughness too.
        const float NdotV = s.params.x, roughness = s.params.y;
        const vec3 V = vec3(sqrt(max(1.0 - NdotV * NdotV, 0.0)), 0.0, NdotV);
        const float r = clamp(roughness, kMinPerceptualRoughness, 1.0);
        const float alpha = r * r;
        float sum = 0.0;
        for (uint k = 0; k < uint(ALBEDO_SAMPLES); ++k) {
            const vec2 u = hammersley(k, uint(ALBEDO_SAMPLES));
            // cos^2 = (1 - u) / (1 + (a^2 - 1) u), with the denominator written as (1 - u) + a^2 u: the
            // usual form cancels catastrophically in fp32 when a is small and u is near 1.
            const float cosThetaH = sqrt((1.0 - u.x) / ((1.0 - u.x) + alpha * alpha * u.x));
            const float sinThetaH = sqrt(max(1.0 - cosThetaH * cosThetaH, 0.0));
            const float phi = 2.0 * kPi * u.y;
            const vec3 H = vec3(sinThetaH * cos(phi), sinThetaH * sin(phi), cosThetaH);
            const float VdotH = dot(V, H);
            const vec3 L = 2.0 * VdotH * H - V;
            if (L.z <= 0.0 || VdotH <= 0.0) continue;
            const float pdf = distributionGgx(cosThetaH, alpha) * cosThetaH / (4.0 * VdotH);
            sum += specularGgx(NdotV, L.z, cosThetaH, roughness) * L.z / pdf;
        }
        results[2 * i] = vec4(sum / float(ALBEDO_SAMPLES), 0.0, 0.0, 0.0);
        results[2 * i + 1] = vec4(0.0);
    }
}
//< shader
