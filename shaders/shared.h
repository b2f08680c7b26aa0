// Layouts shared by GLSL and C++: one definition, included by the shaders and by the chapters. The C++
// side checks sizes and offsets against the std140 (uniform) and std430 (push constant) rules.
#ifndef VKT_SHARED_H
#define VKT_SHARED_H

#ifdef __cplusplus
#include <glm/glm.hpp>

#include <cstddef>
namespace vkt::shared {
using glm::mat4;
using glm::vec2;
using glm::vec3;
using glm::vec4;
#endif

//> frame-uniforms
// Set 0, binding 0: one buffer per frame in flight, rewritten by the CPU every frame.
struct FrameUniforms {
    mat4 model;
    mat4 view;
    mat4 projection; // Vulkan's clip space: depth 0..1, +Y down (the Y flip lives here)
};

//< frame-uniforms

//> push-constants
// Chapter 07's push constants: a few bytes recorded straight into the command buffer, per draw.
struct DrawPush {
    vec4 tint;      // multiplies the vertex colour
    float exposure; // multiplies the result (1 = unchanged)
    // vec4 alignment: the block's size is a multiple of 16 bytes
    float pad1;
    float pad2;
    float pad3;
};

// Chapter 09's: the same fields, and a switch for the diffuse lighting its model shaders add.
struct ModelPush {
    vec4 tint;
    float exposure;
    float lighting; // 0 = flat colour, 1 = diffuse lighting
    float pad1;
    float pad2;
};
//< push-constants

// bench/depth_sweep: one screen-filling triangle at view-space distance `distance`, in one colour.
struct DepthPairPush {
    mat4 projection;
    vec4 colour;
    float distance;
    float pad1;
    float pad2;
    float pad3;
};

#ifdef __cplusplus
//> layout-checks
// std140 (uniform blocks) puts a mat4 on a 16-byte boundary and rounds a block to 16 bytes;
// std430 (push constants) does the same for vec4. These checks fail the build if the C++ side ever
// disagrees with what GLSL will read.
static_assert(sizeof(FrameUniforms) == 192 && offsetof(FrameUniforms, view) == 64 &&
              offsetof(FrameUniforms, projection) == 128);
static_assert(sizeof(DrawPush) == 32 && offsetof(DrawPush, tint) == 0 && offsetof(DrawPush, exposure) == 16);
static_assert(sizeof(DepthPairPush) == 96 && offsetof(DepthPairPush, colour) == 64 &&
              offsetof(DepthPairPush, distance) == 80);
static_assert(sizeof(ModelPush) == 32 && offsetof(ModelPush, exposure) == 16 && offsetof(ModelPush, lighting) == 20);
//< layout-checks
} // namespace vkt::shared
#endif

#endif
