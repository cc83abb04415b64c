// hw2.vert: the hw2 interface's own vertex shader (docs/SHADER_INTERFACES.md), as the
// course's scene viewer has it: it hands on the OBJECT-space point and normal, so the
// fragment shader must transform them (modelview, and its inverse transpose for N).
#version 330 core
layout (location = 0) in vec3 position;
layout (location = 1) in vec3 normal;
uniform mat4 modelview;
uniform mat4 projection;
out vec3 mynormal;
out vec4 myvertex;

void main() {
    gl_Position = projection * modelview * vec4(position, 1.0f);
    mynormal = normal;
    myvertex = vec4(position, 1.0f);
}
