#version 450
#extension GL_GOOGLE_include_directive : require
//> shader
// Chapter 07: vertices from a vertex buffer, transformed by the per-frame uniform buffer.
#include "shared.h"

layout(set = 0, binding = 0) uniform Frame { FrameUniforms frame; };
layout(push_constant) uniform Push { DrawPush push; };

layout(location = 0) in vec3 inPosition;
layout(location = 1) in vec3 inNormal;
layout(location = 2) in vec2 inUv;
layout(location = 3) in vec3 inColour;

layout(location = 0) out vec3 colour;
layout(location = 1) out vec2 uv;

void main() {
    gl_Position = frame.projection * frame.view * frame.model * vec4(inPosition, 1.0);
    colour = inColour * push.tint.rgb * push.exposure;
    uv = inUv;
}
//< shader
