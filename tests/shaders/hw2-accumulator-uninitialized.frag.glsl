// A buggy hw2 shader: the light sum is declared without a value and added to (GLSL
// leaves it undefined). The shader check reads the text and names the line.
#version 330 core
in vec4 myvertex;
in vec3 mynormal;
out vec4 fragColor;
uniform vec4 lightposn[10];
uniform vec4 lightcolor[10];
uniform int numused;
uniform vec4 ambient, diffuse, specular, emission;
uniform float shininess;
uniform mat4 modelview;

void main() {
    vec4 p = modelview * myvertex;
    vec3 P = p.xyz / p.w;
    vec3 N = normalize(transpose(inverse(mat3(modelview))) * mynormal);
    vec3 E = normalize(-P);
    vec3 sum;
    for (int i = 0; i < numused; ++i) {
        vec3 L = lightposn[i].w == 0.0 ? normalize(lightposn[i].xyz) : normalize(lightposn[i].xyz / lightposn[i].w - P);
        vec3 H = normalize(L + E);
        sum += lightcolor[i].rgb * (diffuse.rgb * max(dot(N, L), 0.0) + specular.rgb * pow(max(dot(N, H), 0.0), shininess));
    }
    fragColor = vec4(sum + ambient.rgb + emission.rgb, 1.0);
}
