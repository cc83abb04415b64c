// baseline.frag: constant outputs into the same six render targets as surface.frag,
// so the bare draw writes as many bytes per pixel as a real one. BASELINE_IDS = 1
// also writes gl_PrimitiveID and the object id, as the real program must: on
// llvmpipe, reading gl_PrimitiveID without a geometry shader sends every triangle
// through the draw module's primitive assembler, a cost of its own that the
// benchmark reports separately. BASELINE_PHONG_INPUTS (with the ids) also writes the
// interpolated eye-space position and normal Phong shades with, as they arrive: the
// price of interpolating them, without any of the shading.

layout(location = 0) out vec4 colorOut;
layout(location = 1) out vec4 ambientOut;
layout(location = 2) out vec4 diffuseOut;
layout(location = 3) out vec4 specularOut;
layout(location = 4) out vec4 normalOut;
layout(location = 5) out vec4 positionOut;

void main() {
    colorOut = vec4(1.0f);
    ambientOut = vec4(0.0f);
#if BASELINE_IDS
    diffuseOut = vec4(0.0f, 0.0f, 0.0f, float(gl_PrimitiveID));
    specularOut = vec4(0.0f, 0.0f, 0.0f, float(objectId));
#else
    diffuseOut = vec4(0.0f);
    specularOut = vec4(0.0f);
#endif
#if BASELINE_PHONG_INPUTS
    normalOut = vec4(eyeNormal, 0.0f);
    positionOut = vec4(eyePosition, -eyePosition.z);
#else
    normalOut = vec4(0.0f);
    positionOut = vec4(0.0f);
#endif
}
