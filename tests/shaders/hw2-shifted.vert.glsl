// Bug: the vertex shader puts the vertices elsewhere (shifted in clip space): the
// pictures differ in coverage, which the diagnosis says.
#version 330 core
layout (location = 0) in vec3 position;
layout (location = 1) in vec3 normal;
uniform mat4 modelview;
uniform mat4 projection;
out vec3 mynormal;
out vec4 myvertex;

void main() {
    gl_Position = projection * modelview * vec4(position, 1.0f) + vec4(0.1, 0.0, 0.0, 0.0);
    mynormal = normal;
    myvertex = vec4(position, 1.0f);
}
