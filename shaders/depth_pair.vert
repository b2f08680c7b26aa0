#version 450
#extension GL_GOOGLE_include_directive : require
//> shader
// bench/depth_sweep: a triangle that covers the whole screen at one view-space distance, so every
// pixel gets the same depth and only the depth buffer's precision decides which of two wins.
#include "shared.h"

layout(push_constant) uniform Push { DepthPairPush push; };
layout(location = 0) out vec4 colour;

void main() {
    // Corners (-1,-1), (3,-1), (-1,3), scaled so that the triangle covers the whole 60-degree
    // view at this distance (the hypotenuse passes outside the corner (1, 1) of the screen).
    const vec2 corner = vec2((gl_VertexIndex << 1) & 2, gl_VertexIndex & 2) * 2.0 - 1.0;
    const float d = push.distance;
    gl_Position = push.projection * vec4(corner * (0.6 * d), -d, 1.0);
    colour = push.colour;
}
//< shader
