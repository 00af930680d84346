#version 450 core
// One triangle covering the viewport from gl_VertexID alone (3 vertices, no attributes), at the
// far plane.
void main() {
    const vec2 corner = vec2((gl_VertexID << 1) & 2, gl_VertexID & 2);
    gl_Position = vec4(corner * 2.0 - 1.0, 1.0, 1.0);
}
