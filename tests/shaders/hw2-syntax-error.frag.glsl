// A compile error on line 8 (a missing semicolon), reported there.
#version 330 core
in vec4 myvertex;
out vec4 fragColor;
uniform vec4 ambient;

void main() {
    vec4 c = ambient
    fragColor = c;
}
