#version 450
//> shader
// Chapter 06: the first triangle. No vertex buffer yet: positions and colours come from constant
// arrays indexed by gl_VertexIndex. Vulkan's clip space has +Y pointing down the screen, so the
// first vertex (y = -0.6) is the top one.
layout(location = 0) out vec3 colour;

const vec2 kPositions[3] = vec2[](vec2(0.0, -0.6), vec2(0.6, 0.6), vec2(-0.6, 0.6));
const vec3 kColours[3] = vec3[](vec3(1.0, 0.0, 0.0), vec3(0.0, 1.0, 0.0), vec3(0.0, 0.0, 1.0));

void main() {
    gl_Position = vec4(kPositions[gl_VertexIndex], 0.0, 1.0);
    colour = kColours[gl_VertexIndex];
}
//< shader
