// A correct hw2 fragment shader for hw2-eye-space.vert.glsl (transforms in the vertex
// shader), written with a function per term instead of a per-light helper.
#version 330 core
in vec4 myvertex;
in vec3 mynormal;
out vec4 fragColor;

uniform vec4 lightposn[10];
uniform vec4 lightcolor[10];
uniform int numused;
uniform vec4 ambient;
uniform vec4 diffuse;
uniform vec4 specular;
uniform vec4 emission;
uniform float shininess;

vec3 toLight(int i, vec3 point) {
    if (lightposn[i].w == 0.0) return normalize(lightposn[i].xyz);
    return normalize(lightposn[i].xyz / lightposn[i].w - point);
}

float lambertian(vec3 n, vec3 l) { return max(dot(n, l), 0.0); }
float blinn(vec3 n, vec3 h) { return pow(max(dot(n, h), 0.0), shininess); }

void main() {
    vec3 point = myvertex.xyz / myvertex.w;
    vec3 n = normalize(mynormal);
    vec3 e = normalize(vec3(0.0) - point);
    vec4 c = emission + ambient;
    for (int i = 0; i < numused; ++i) {
        vec3 l = toLight(i, point);
        vec3 h = normalize(l + e);
        c += lightcolor[i] * (diffuse * lambertian(n, l) + specular * blinn(n, h));
    }
    fragColor = c;
}
