// A vertex shader of one's own for hw2 (--vertex): the transforms done here, so the
// fragment shader receives eye-space myvertex and mynormal.
#version 330 core
layout (location = 0) in vec3 position;
layout (location = 1) in vec3 normal;
uniform mat4 modelview;
uniform mat4 projection;
out vec3 mynormal;
out vec4 myvertex;

void main() {
    myvertex = modelview * vec4(position, 1.0);
    mynormal = transpose(inverse(mat3(modelview))) * normal;
    gl_Position = projection * myvertex;
}
