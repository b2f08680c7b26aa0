#version 450
// bench/bandwidth: writes (COPY = 0) or copies (COPY = 1) a buffer of uvec4s, 16 bytes per
// invocation per step, in a grid-stride loop so that any size fits in a bounded dispatch.
//> shader
layout(local_size_x = 256) in;
layout(constant_id = 0) const int COPY = 0;

layout(std430, binding = 0) writeonly buffer Destination { uvec4 dst[]; };
layout(std430, binding = 1) readonly buffer Source { uvec4 src[]; };
layout(push_constant) uniform Push { uint count; } push; // uvec4 elements

void main() {
    const uint stride = gl_NumWorkGroups.x * gl_WorkGroupSize.x;
    for (uint i = gl_GlobalInvocationID.x; i < push.count; i += stride)
        dst[i] = COPY == 1 ? src[i] : uvec4(i, i ^ 0x5a5a5a5au, ~i, 1u);
}
//< shader
