// baseline.vert: the least a vertex shader can do with the scene's mesh (transform
// the position), for the benchmark's bare draw: what llvmpipe itself needs.

layout(location = 0) in vec3 objectPosition;

void main() {
    gl_Position = projection * (modelView * vec4(objectPosition, 1.0f));
}
