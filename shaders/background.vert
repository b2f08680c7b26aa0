#version 450
#extension GL_GOOGLE_include_directive : require
//> shader
// Chapter 10: the environment drawn behind the scene. One triangle over the screen (the corners
// of fullscreen.vert) at depth 0, the far plane of reverse-Z: the depth test keeps it behind
// everything the pass has drawn, and it writes no depth. Each corner carries the world-space view
// ray through it; a ray through a pixel is a linear function of the pixel's position, so the
// rasterizer's interpolation gives each pixel its own.
#include "shared.h"

layout(push_constant) uniform Push { BackgroundPush push; };
layout(location = 0) out vec3 ray;

void main() {
    const vec2 uv = vec2((gl_VertexIndex << 1) & 2, gl_VertexIndex & 2);
    gl_Position = vec4(uv * 2.0 - 1.0, 0.0, 1.0);
    ray = push.rays[gl_VertexIndex].xyz;
}
//< shader
