#version 450
//> shader
// The interpolated colour, unchanged.
layout(location = 0) in vec4 colour;
layout(location = 0) out vec4 outColour;

void main() { outColour = colour; }
//< shader
