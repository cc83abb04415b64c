// The course's old framework style (GLSL 1.20, fixed-function state): refused.
#version 120
varying vec4 myvertex;
varying vec3 mynormal;
uniform vec4 ambient;

void main() {
    vec4 p = gl_ModelViewMatrix * myvertex;
    vec3 n = normalize(gl_NormalMatrix * mynormal);
    gl_FragColor = ambient + vec4(n * 0.0, 0.0) + p * 0.0;
}
