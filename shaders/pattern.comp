#version 450
//> shader
// Chapter 05: writes one of three patterns into a storage image. Which one, and its scale, are
// specialization constants: fixed when the pipeline is built, folded by the compiler.
// 8x8 = 64 invocations per workgroup: every device must support at least 128
// (maxComputeWorkGroupInvocations), so 16x16 = 256 would not be portable.
layout(local_size_x = 8, local_size_y = 8) in;

layout(constant_id = 0) const int PATTERN = 0; // 0 checker, 1 rings, 2 gradient
layout(constant_id = 1) const int CELL = 16;   // checker cell / ring period, in pixels

layout(binding = 0, rgba8) uniform writeonly image2D target;

void main() {
    ivec2 p = ivec2(gl_GlobalInvocationID.xy);
    ivec2 size = imageSize(target);
    if (p.x >= size.x || p.y >= size.y) return; // the last groups overhang the image
    vec3 c;
    if (PATTERN == 0) {
        bool odd = ((p.x / CELL + p.y / CELL) & 1) == 1;
        c = odd ? vec3(0.9, 0.3, 0.15) : vec3(0.1, 0.25, 0.8);
    } else if (PATTERN == 1) {
        float d = distance(vec2(p) + 0.5, vec2(size) * 0.5);
        float v = 0.5 + 0.5 * cos(d * 6.28318530718 / float(CELL));
        c = vec3(v, 0.5 * v, 1.0 - v);
    } else {
        c = vec3(float(p.x) / float(max(size.x - 1, 1)), float(p.y) / float(max(size.y - 1, 1)), 0.5);
    }
    imageStore(target, p, vec4(c, 1.0));
}
//< shader
