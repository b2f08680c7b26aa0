#version 450
//> shader
// Chapter 06: the interpolated vertex colour, linear; the _SRGB target encodes it on write.
layout(location = 0) in vec3 colour;
layout(location = 0) out vec4 outColour;

void main() { outColour = vec4(colour, 1.0); }
//< shader
