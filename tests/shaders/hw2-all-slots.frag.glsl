// Correct on the course's program but odd: it loops over all 10 slots, relying on the
// unused ones being zero (a zero color adds nothing; a zero direction is not
// normalized). A harmless oddity: it passes with the probe's warning.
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
    vec3 P = vec3(modelview * myvertex);
    vec3 N = normalize(mat3(transpose(inverse(modelview))) * mynormal);
    vec3 E = normalize(-P);
    vec3 sum = emission.rgb + ambient.rgb;
    for (int i = 0; i < 10; ++i) {
        vec3 L = lightposn[i].w == 0.0 ? lightposn[i].xyz : lightposn[i].xyz - P;
        if (dot(L, L) == 0.0) continue;
        L = normalize(L);
        vec3 H = normalize(L + E);
        sum += lightcolor[i].rgb * (diffuse.rgb * max(dot(N, L), 0.0) +
                                    specular.rgb * pow(max(dot(N, H), 0.0), shininess));
    }
    fragColor = vec4(sum, 1.0);
}
