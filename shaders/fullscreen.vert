#version 450
//> shader
// One triangle that covers the screen, from gl_VertexIndex alone (no vertex buffer): corners at
// (-1,-1), (3,-1), (-1,3) in clip space; uv runs 0..1 over the visible part.
layout(location = 0) out vec2 uv;

void main() {
    uv = vec2((gl_VertexIndex << 1) & 2, gl_VertexIndex & 2);
    gl_Position = vec4(uv * 2.0 - 1.0, 0.0, 1.0);
}
//< shader
