// baseline.vert: the least a vertex shader can do with the scene's mesh (transform
// the position), for the benchmark's bare draw: what llvmpipe itself needs. With
// BASELINE_PHONG_INPUTS it also hands on what surface.vert hands Phong's fragment
// shader (interface.glsl), computed the same way.

layout(location = 0) in vec3 objectPosition;
#if BASELINE_PHONG_INPUTS
layout(location = 1) in vec3 objectNormal;
#endif

void main() {
#if BASELINE_PHONG_INPUTS
    vec3 position = (modelView * vec4(objectPosition, 1.0f)).xyz;
    gl_Position = projection * vec4(position, 1.0f);
    eyePosition = position;
    eyeNormal = normalMatrix * objectNormal;
#else
    gl_Position = projection * (modelView * vec4(objectPosition, 1.0f));
#endif
}
