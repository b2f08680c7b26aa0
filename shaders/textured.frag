#version 450
//> shader
// Chapters 08-09: the texture, sampled with the chapter's sampler, times the vertex colour.
// The _SRGB texture format decodes to linear in the sampler; the _SRGB target encodes again.
layout(set = 0, binding = 1) uniform sampler2D albedo;

layout(location = 0) in vec3 colour;
layout(location = 1) in vec2 uv;
layout(location = 0) out vec4 outColour;

void main() { outColour = texture(albedo, uv) * vec4(colour, 1.0); }
//< shader
