#include "raster/uniform_layout.h"

#include <stdexcept>
#include <string>

#include "scenes/camera.h"
#include "scenes/light_order.h"
#include "raster/check.h"
#include "raster/gl.h"
#include "raster/gl_check.h"

namespace shadecheck::raster {

ObjectUniforms objectUniforms(const scenes::Camera& camera, const scenes::Object& object) {
    ObjectUniforms u{};
    u.modelView = scenes::modelViewMatrix(camera.view, object.model);
    if (glm::determinant(glm::dmat3{glm::dmat4(u.modelView)}) == 0.0) {
        // The parser refuses `scale 0`; products of tiny scales can still get here.
        throw scenes::SceneError(object.location, "the object's transform is singular: it has no normal matrix");
    }
    const glm::mat3 normals = scenes::normalMatrix(u.modelView);
    for (int column = 0; column < 3; ++column) u.normalMatrix[column] = glm::vec4(normals[column], 0.0f);
    u.ambient = object.material.ambient;
    u.diffuse = object.material.diffuse;
    u.specular = object.material.specular;
    u.emission = object.material.emission;
    u.shininess = object.material.shininess;
    u.objectId = object.id;
    return u;
}

LightUniforms lightUniforms(const scenes::Scene& scene) {
    LightUniforms lights;
    // Each kind's array in the order the shader's loop over it sums (scenes/light_order.h).
    for (std::size_t index : scenes::lightSumOrder(scene.lights)) {
        const scenes::Light& light = scene.lights[index];
        switch (light.type) {
            case scenes::LightType::directional: {
                DirectionalLightUniforms u{};
                u.direction = light.direction;
                u.color = light.color;
                lights.directional.push_back(u);
                break;
            }
            case scenes::LightType::point: {
                PointLightUniforms u{};
                u.position = light.position;
                u.color = light.color;
                u.attenuation = light.attenuation;
                lights.point.push_back(u);
                break;
            }
            case scenes::LightType::spot: {
                SpotLightUniforms u{};
                u.position = light.position;
                u.direction = light.direction;
                u.color = light.color;
                u.attenuation = light.attenuation;
                u.cosCutoff = light.spotCosCutoff();
                u.exponent = light.spotExponent;
                lights.spot.push_back(u);
                break;
            }
        }
    }
    return lights;
}

namespace {

struct Member {
    const char* name;     // as the driver names it: "shininess", "pointLights[0].color"
    std::size_t offset;   // offsetof in the C++ mirror (plus the array stride for [1])
};

// Checks one block if the program has it (a block the program does not use may be
// optimised away) and binds it.
void checkBlock(GLuint program, const char* block, GLuint binding, std::size_t size,
                std::initializer_list<Member> members) {
    const GLuint index = glGetUniformBlockIndex(program, block);
    checkGl("glGetUniformBlockIndex");
    if (index == GL_INVALID_INDEX) return;
    glUniformBlockBinding(program, index, binding);
    GLint driverSize = 0;
    glGetActiveUniformBlockiv(program, index, GL_UNIFORM_BLOCK_DATA_SIZE, &driverSize);
    checkGl("glUniformBlockBinding");
    RASTER_CHECK_EQ(static_cast<long long>(driverSize), static_cast<long long>(size),
                    std::string(block) + " (uniforms.glsl vs uniform_layout.h)");
    for (const Member& member : members) {
        GLuint uniform = GL_INVALID_INDEX;
        glGetUniformIndices(program, 1, &member.name, &uniform);
        if (uniform == GL_INVALID_INDEX) continue;  // not active: nothing reads it
        GLint offset = -1;
        glGetActiveUniformsiv(program, 1, &uniform, GL_UNIFORM_OFFSET, &offset);
        checkGl("glGetActiveUniformsiv");
        RASTER_CHECK_EQ(static_cast<long long>(offset), static_cast<long long>(member.offset),
                        std::string(block) + "." + member.name + " (uniforms.glsl vs uniform_layout.h)");
    }
}

}  // namespace

void bindUniformBlocks(unsigned int program, const ProgramKey& key) {
    checkBlock(program, "CameraBlock", cameraBinding, sizeof(CameraUniforms),
               {{"projection", offsetof(CameraUniforms, projection)}});
    checkBlock(program, "ObjectBlock", objectBinding, sizeof(ObjectUniforms),
               {{"modelView", offsetof(ObjectUniforms, modelView)},
                {"normalMatrix", offsetof(ObjectUniforms, normalMatrix)},
                {"materialAmbient", offsetof(ObjectUniforms, ambient)},
                {"materialDiffuse", offsetof(ObjectUniforms, diffuse)},
                {"materialSpecular", offsetof(ObjectUniforms, specular)},
                {"materialEmission", offsetof(ObjectUniforms, emission)},
                {"shininess", offsetof(ObjectUniforms, shininess)},
                {"objectId", offsetof(ObjectUniforms, objectId)}});
    // Element [1] pins the array stride (sizeof the struct); it exists only when the
    // program has two lights of that kind and is skipped otherwise.
    constexpr std::size_t dl = sizeof(DirectionalLightUniforms);
    checkBlock(program, "DirectionalLightBlock", directionalLightBinding,
               dl * static_cast<std::size_t>(key.directionalLights),
               {{"directionalLights[0].direction", offsetof(DirectionalLightUniforms, direction)},
                {"directionalLights[0].color", offsetof(DirectionalLightUniforms, color)},
                {"directionalLights[1].direction", dl + offsetof(DirectionalLightUniforms, direction)}});
    constexpr std::size_t pl = sizeof(PointLightUniforms);
    checkBlock(program, "PointLightBlock", pointLightBinding,
               pl * static_cast<std::size_t>(key.pointLights),
               {{"pointLights[0].position", offsetof(PointLightUniforms, position)},
                {"pointLights[0].color", offsetof(PointLightUniforms, color)},
                {"pointLights[0].attenuation", offsetof(PointLightUniforms, attenuation)},
                {"pointLights[1].position", pl + offsetof(PointLightUniforms, position)}});
    constexpr std::size_t sl = sizeof(SpotLightUniforms);
    checkBlock(program, "SpotLightBlock", spotLightBinding,
               sl * static_cast<std::size_t>(key.spotLights),
               {{"spotLights[0].position", offsetof(SpotLightUniforms, position)},
                {"spotLights[0].direction", offsetof(SpotLightUniforms, direction)},
                {"spotLights[0].color", offsetof(SpotLightUniforms, color)},
                {"spotLights[0].attenuation", offsetof(SpotLightUniforms, attenuation)},
                {"spotLights[0].cosCutoff", offsetof(SpotLightUniforms, cosCutoff)},
                {"spotLights[0].exponent", offsetof(SpotLightUniforms, exponent)},
                {"spotLights[1].position", sl + offsetof(SpotLightUniforms, position)}});
}

}  // namespace shadecheck::raster
