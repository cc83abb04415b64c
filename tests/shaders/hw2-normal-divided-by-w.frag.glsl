// A buggy hw2 shader: the normal transformed as a point, modelview * vec4(n, 1), and
// divided by w, so the camera's translation is added to it.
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

vec3 shadeOne(vec3 L, vec3 color, vec3 N, vec3 E) {
    vec3 H = normalize(L + E);
    return color * (diffuse.rgb * max(dot(N, L), 0.0) + specular.rgb * pow(max(dot(N, H), 0.0), shininess));
}

void main() {
    vec4 p = modelview * myvertex;
    vec3 P = p.xyz / p.w;
    vec4 n = modelview * vec4(mynormal, 1.0);
    vec3 N = normalize(n.xyz / n.w);
    vec3 E = normalize(-P);
    vec3 sum = emission.rgb + ambient.rgb;
    for (int i = 0; i < numused; ++i) {
        vec3 L = lightposn[i].w == 0.0 ? normalize(lightposn[i].xyz) : normalize(lightposn[i].xyz / lightposn[i].w - P);
        sum += shadeOne(L, lightcolor[i].rgb, N, E);
    }
    fragColor = vec4(sum, 1.0);
}
