#version 450
// Chapter 11: a particle's light, added to the HDR image (additive blending: no order needed).
// A billboard is a soft disc: full in the middle, nothing at its rim; a point is one flat pixel.
layout(location = 0) in vec2 corner;
layout(location = 1) in vec3 radiance;
layout(location = 0) out vec4 colour;

void main() {
    const float r2 = dot(corner, corner);
    const float falloff = r2 >= 1.0 ? 0.0 : (1.0 - r2) * (1.0 - r2);
    colour = vec4(radiance, falloff); // the blend weights the source by its alpha
}
