// A correct lecture-interface shader in another style: one function for both lights,
// vec3 arithmetic, the point light's position dehomogenized inline.
#version 330 core
in vec4 myvertex;
in vec3 mynormal;
out vec4 fragColor;

uniform vec3 light0dirn;
uniform vec4 light0color, light1posn, light1color;
uniform vec4 ambient, diffuse, specular;
uniform float shininess;

vec3 shade(vec3 L, vec3 lightColor, vec3 N, vec3 E) {
    vec3 H = normalize(L + E);
    return lightColor * (diffuse.rgb * max(dot(N, L), 0.0) + specular.rgb * pow(max(dot(N, H), 0.0), shininess));
}

void main() {
    vec3 P = myvertex.xyz / myvertex.w;
    vec3 N = normalize(mynormal);
    vec3 E = normalize(-P);
    vec3 c = ambient.rgb;
    c += shade(normalize(light0dirn), light0color.rgb, N, E);
    c += shade(normalize(light1posn.xyz / light1posn.w - P), light1color.rgb, N, E);
    fragColor = vec4(c, 1.0);
}
