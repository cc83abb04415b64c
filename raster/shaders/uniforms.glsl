// uniforms.glsl: the uniform blocks of the surface programs (std140).
// Keep in sync: raster/uniform_layout.h is the source of truth (C++ structs with
// static_asserts on their std140 offsets); every program checks at link time that
// the driver's offsets equal the C++ ones (raster/uniform_layout.cpp), so a mismatch
// fails loudly instead of shading with shifted data. Binding points are set from C++.
// DIRECTIONAL_LIGHTS, POINT_LIGHTS and SPOT_LIGHTS are #defines written by
// raster/shader_source.cpp; a block for a kind with no lights is not declared.

// Eye to clip: the scene camera's projection (gluPerspective).
layout(std140) uniform CameraBlock {
    mat4 projection;
};

// One object: its transform to eye space and its material, latched in the scene.
layout(std140) uniform ObjectBlock {
    mat4 modelView;      // object to eye: view * model
    mat3 normalMatrix;   // inverse transpose of modelView's upper 3x3, from C++
    vec3 materialAmbient;
    vec3 materialDiffuse;
    vec3 materialSpecular;
    vec3 materialEmission;
    float shininess;
    int objectId;        // Object::id, written to the objectID layer
};

// Lights, already in eye space (scenes/ moved them with the view matrix).
#if DIRECTIONAL_LIGHTS > 0
struct DirectionalLightData {
    vec3 direction;      // unit, towards the light
    vec3 color;
};
layout(std140) uniform DirectionalLightBlock {
    DirectionalLightData directionalLights[DIRECTIONAL_LIGHTS];
};
#endif

#if POINT_LIGHTS > 0
struct PointLightData {
    vec3 position;
    vec3 color;
    vec3 attenuation;    // c0 c1 c2; read only when ATTENUATION is on
};
layout(std140) uniform PointLightBlock {
    PointLightData pointLights[POINT_LIGHTS];
};
#endif

#if SPOT_LIGHTS > 0
struct SpotLightData {
    vec3 position;
    vec3 direction;      // unit, along the beam
    vec3 color;
    vec3 attenuation;    // c0 c1 c2; read only when ATTENUATION is on
    float cosCutoff;     // cos(cutoff), computed once in C++ (see spotFalloff)
    float exponent;
};
layout(std140) uniform SpotLightBlock {
    SpotLightData spotLights[SPOT_LIGHTS];
};
#endif
