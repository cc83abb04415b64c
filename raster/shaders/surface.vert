// surface.vert: object space to eye and clip space; Gouraud and flat shade here.
// Attribute locations: keep in sync with raster/scene_buffers.h (positionAttribute,
// normalAttribute).

layout(location = 0) in vec3 objectPosition;
layout(location = 1) in vec3 objectNormal;

void main() {
    // Scene transforms are affine, so w stays exactly 1 (0*x + 0*y + 0*z + 1*1).
    vec3 position = (modelView * vec4(objectPosition, 1.0f)).xyz;
    gl_Position = projection * vec4(position, 1.0f);
    eyePosition = position;
    vec3 normal = normalMatrix * objectNormal;
#if SHADING_PHONG
    eyeNormal = normal;
#else
    vec3 unitNormal = normalize(normal);
#if SHADING_FLAT
    eyeNormal = unitNormal;
#else
    eyeNormal = normal;
#endif
    // The ambient layer is the formula's own constant part: shadedColor with no light.
    vertexAmbient = shadedColor(materialAmbient, materialEmission, noLight());
    LightTerms total = sumOfLights(position, unitNormal);
    vertexDiffuse = total.diffuse;
    vertexSpecular = total.specular;
#endif
}
