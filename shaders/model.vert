#version 450
#extension GL_GOOGLE_include_directive : require
//> shader
// Chapter 09: like mesh.vert, and the world-space normal for the fragment shader's lighting.
#include "shared.h"

layout(set = 0, binding = 0) uniform Frame { FrameUniforms frame; };
layout(push_constant) uniform Push { ModelPush push; };

layout(location = 0) in vec3 inPosition;
layout(location = 1) in vec3 inNormal;
layout(location = 2) in vec2 inUv;
layout(location = 3) in vec3 inColour;

layout(location = 0) out vec3 colour;
layout(location = 1) out vec2 uv;
layout(location = 2) out vec3 normal;

void main() {
    gl_Position = frame.projection * frame.view * frame.model * vec4(inPosition, 1.0);
    colour = inColour * push.tint.rgb * push.exposure;
    uv = inUv;
    normal = mat3(frame.model) * inNormal; // the model matrix is a rotation: no inverse-transpose needed
}
//< shader
