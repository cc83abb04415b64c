// lecture.vert: the lecture interface's own vertex shader (docs/SHADER_INTERFACES.md):
// it hands on the EYE-space point and normal, as the slides' mytest3 does with
// gl_ModelViewMatrix and gl_NormalMatrix; here those are uniforms (core profile).
#version 330 core
layout (location = 0) in vec3 position;
layout (location = 1) in vec3 normal;
uniform mat4 modelview;
uniform mat4 projection;
uniform mat3 normalmatrix;  // inverse transpose of mat3(modelview), from C++
out vec3 mynormal;
out vec4 myvertex;

void main() {
    myvertex = modelview * vec4(position, 1.0f);
    mynormal = normalmatrix * normal;
    gl_Position = projection * myvertex;
}
