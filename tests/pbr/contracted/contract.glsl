// Every dot product and cross product of chapter 10's fragment shader contracted into fused
// multiply-adds, as a conformant compiler may contract a * b + c where the source does not say
// `precise` (tests/pbr/uber_contracted.sh includes this before the shading functions).
float cdot(vec2 a, vec2 b) { return fma(a.x, b.x, a.y * b.y); }
float cdot(vec3 a, vec3 b) { return fma(a.x, b.x, fma(a.y, b.y, a.z * b.z)); }
float cdot(vec4 a, vec4 b) { return fma(a.x, b.x, fma(a.y, b.y, fma(a.z, b.z, a.w * b.w))); }
vec3 ccross(vec3 a, vec3 b) {
    return vec3(fma(a.y, b.z, -(a.z * b.y)), fma(a.z, b.x, -(a.x * b.z)), fma(a.x, b.y, -(a.y * b.x)));
}
#define dot cdot
#define cross ccross
