#version 450
//> shader
// Chapter 07: the vertex colour (flat per face of the cube), linear; the sRGB target encodes it.
layout(location = 0) in vec3 colour;
layout(location = 1) in vec2 uv;
layout(location = 0) out vec4 outColour;

void main() { outColour = vec4(colour, 1.0); }
//< shader
