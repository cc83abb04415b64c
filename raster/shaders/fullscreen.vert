// fullscreen.vert: one triangle that covers the whole viewport, from gl_VertexID
// alone (no vertex buffer): clip positions (-1,-1), (3,-1), (-1,3).

void main() {
    vec2 corner = vec2(float((gl_VertexID & 1) << 2) - 1.0f, float((gl_VertexID & 2) << 1) - 1.0f);
    gl_Position = vec4(corner, 0.0f, 1.0f);
}
