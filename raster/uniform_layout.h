// The uniform blocks of the surface programs: std140 C++ mirrors, filled from a Scene.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "raster/shader_source.h"
#include "scenes/scene.h"

namespace shadecheck::raster {

// Source of truth for raster/shaders/uniforms.glsl (keep in sync). std140 rules, as
// used here: vec3 and vec4 align to 16 bytes, a scalar after a vec3 fills its fourth
// slot, mat3 is three vec4 columns, mat4 four, arrays of structs have a stride that is
// the struct's size rounded up to 16. The static_asserts pin every offset; at link
// time bindUniformBlocks() compares each offset with the driver's own.

// Binding points (GLSL 3.30 has no layout(binding = ...) for blocks; set from C++).
enum UniformBinding : unsigned int {
    cameraBinding = 0,
    objectBinding = 1,
    directionalLightBinding = 2,
    pointLightBinding = 3,
    spotLightBinding = 4,
};

struct CameraUniforms {   // CameraBlock
    glm::mat4 projection;
};
static_assert(offsetof(CameraUniforms, projection) == 0);
static_assert(sizeof(CameraUniforms) == 64);

struct ObjectUniforms {   // ObjectBlock
    glm::mat4 modelView;
    glm::vec4 normalMatrix[3];  // mat3: columns 0..2, w unused
    glm::vec3 ambient;
    float unused0;
    glm::vec3 diffuse;
    float unused1;
    glm::vec3 specular;
    float unused2;
    glm::vec3 emission;
    float shininess;            // fills emission's fourth slot
    std::int32_t objectId;
    std::int32_t unused3[3];    // block size rounds up to 16
};
static_assert(offsetof(ObjectUniforms, modelView) == 0);
static_assert(offsetof(ObjectUniforms, normalMatrix) == 64);
static_assert(offsetof(ObjectUniforms, ambient) == 112);
static_assert(offsetof(ObjectUniforms, diffuse) == 128);
static_assert(offsetof(ObjectUniforms, specular) == 144);
static_assert(offsetof(ObjectUniforms, emission) == 160);
static_assert(offsetof(ObjectUniforms, shininess) == 172);
static_assert(offsetof(ObjectUniforms, objectId) == 176);
static_assert(sizeof(ObjectUniforms) == 192);

struct DirectionalLightUniforms {   // DirectionalLightData
    glm::vec3 direction;
    float unused0;
    glm::vec3 color;
    float unused1;
};
static_assert(offsetof(DirectionalLightUniforms, direction) == 0);
static_assert(offsetof(DirectionalLightUniforms, color) == 16);
static_assert(sizeof(DirectionalLightUniforms) == 32);

struct PointLightUniforms {   // PointLightData
    glm::vec3 position;
    float unused0;
    glm::vec3 color;
    float unused1;
    glm::vec3 attenuation;
    float unused2;
};
static_assert(offsetof(PointLightUniforms, position) == 0);
static_assert(offsetof(PointLightUniforms, color) == 16);
static_assert(offsetof(PointLightUniforms, attenuation) == 32);
static_assert(sizeof(PointLightUniforms) == 48);

struct SpotLightUniforms {   // SpotLightData
    glm::vec3 position;
    float unused0;
    glm::vec3 direction;
    float unused1;
    glm::vec3 color;
    float unused2;
    glm::vec3 attenuation;
    float cosCutoff;           // fills attenuation's fourth slot
    float exponent;
    float unused3[3];          // struct size rounds up to 16
};
static_assert(offsetof(SpotLightUniforms, position) == 0);
static_assert(offsetof(SpotLightUniforms, direction) == 16);
static_assert(offsetof(SpotLightUniforms, color) == 32);
static_assert(offsetof(SpotLightUniforms, attenuation) == 48);
static_assert(offsetof(SpotLightUniforms, cosCutoff) == 60);
static_assert(offsetof(SpotLightUniforms, exponent) == 64);
static_assert(sizeof(SpotLightUniforms) == 80);

// The object's block. Throws scenes::SceneError at the object's line if its
// transform is singular.
ObjectUniforms objectUniforms(const scenes::Camera& camera, const scenes::Object& object);

// The scene's lights split by kind, each kind in the order the shader sums it
// (raster/shaders/lighting.glsl: the kinds one after another), which is
// scenes/light_order.h's: lightSumOrder is directional, then point, then spot.
struct LightUniforms {
    std::vector<DirectionalLightUniforms> directional;
    std::vector<PointLightUniforms> point;
    std::vector<SpotLightUniforms> spot;
};
LightUniforms lightUniforms(const scenes::Scene& scene);

// Binds the program's blocks to the binding points above and checks that the driver
// laid each one out as the structs say: every active member's offset, the array
// stride of the light arrays, and each block's size. Throws std::logic_error naming
// the member (a keep-in-sync slip between uniforms.glsl and this header).
void bindUniformBlocks(unsigned int program, const ProgramKey& key);

}  // namespace shadecheck::raster
