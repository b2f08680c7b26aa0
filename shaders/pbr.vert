#version 450
#extension GL_GOOGLE_include_directive : require
//> shader
// Chapter 10: world-space position, normal and tangent for the fragment shader's lighting.
#include "shared.h"
#include "include/brdf.glsl"

layout(set = 0, binding = 0) uniform Frame { PbrFrame frame; };
layout(push_constant) uniform Push { PbrPush push; };

layout(location = 0) in vec3 inPosition;
layout(location = 1) in vec3 inNormal;
layout(location = 2) in vec2 inUv;
layout(location = 3) in vec4 inTangent; // xyz: tangent, w: +1 or -1, the bitangent's handedness

// Effects on demand (effects.hpp): each output is written only if the variant's fragment shader
// reads it (no UVs without textures, no tangents without a normal map, nothing but the position
// when nothing is lit); frozen per variant, the unused outputs go with the code writing them.
layout(constant_id = 0) const bool WORLD_POSITION = true; // location 0
layout(constant_id = 1) const bool NORMAL = true;         // location 1
layout(constant_id = 2) const bool UVS = true;            // location 2
layout(constant_id = 3) const bool TANGENTS = true;       // location 3

layout(location = 0) out vec3 worldPosition;
layout(location = 1) out vec3 normal;
layout(location = 2) out vec2 uv;
layout(location = 3) out vec4 tangent;

void main() {
    const vec4 world = push.model * vec4(inPosition, 1.0);
    // The position the fragment shader lights, made finite and held within 10^17 of the origin
    // (a NaN becomes 0): what the rasterizer interpolates from it stays within 10^18, so a point's
    // offset to a light or the camera has a squared length in float, and the fragment shader needs
    // no test of its own.
#if BRDF_GUARDS
    if (WORLD_POSITION) worldPosition = clamp(finiteOr(world.xyz, 0.0), vec3(-1e17), vec3(1e17));
#else
    if (WORLD_POSITION) worldPosition = world.xyz;
#endif
    gl_Position = frame.projection * frame.view * world;
    // Normals transform by the inverse transpose: a non-uniform scale would tilt them otherwise.
    // Tangents lie in the surface and transform like positions. Both leave as unit vectors (a zero
    // or broken tangent as zero, which the fragment shader reads as "no tangent"): guarded here,
    // once per vertex, so that what the rasterizer interpolates is finite and at most 1 long, and
    // the fragment shader normalizes it without the guards of safeNormalize.
    const mat3 linearPart = mat3(push.model);
    if (NORMAL) normal = safeNormalize(transpose(inverse(linearPart)) * inNormal, vec3(0.0, 1.0, 0.0));
    // A mirroring transform (negative determinant) flips the bitangent too.
    if (TANGENTS)
        tangent = vec4(safeNormalize(linearPart * inTangent.xyz, vec3(0.0)),
                       determinant(linearPart) < 0.0 ? -inTangent.w : inTangent.w);
    if (UVS) uv = inUv;
}
//< shader
