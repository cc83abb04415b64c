#include "verify/shader_scenes.h"

#include <array>

#include "scenes/scene_error.h"
#include "verify/shipped_scenes.h"

namespace shadecheck::verify {

std::span<const ShippedScene> shippedShaderScenes() {
    static const std::array<ShippedScene, 3> scenes = {shipped::emissionTwoLights, shipped::manyLights,
                                                       shipped::farFromOrigin};
    return scenes;
}

std::vector<SceneInput> readShippedShaderScenes(raster::ShaderInterface shaderInterface,
                                                const scenes::ParseOptions& options) {
    std::vector<SceneInput> inputs;
    for (const ShippedScene& shippedScene : shippedShaderScenes()) {
        const std::string path(shippedScene.path);
        SceneInput input{path, std::nullopt, ""};
        try {
            scenes::Scene scene = scenes::parseSceneText(shippedScene.text, path, ".", options);
            checkExpectations(scene);
            if (!raster::interfaceRefusal(shaderInterface, scene).empty()) continue;
            input.scene = std::move(scene);
        } catch (const scenes::SceneError& error) {
            input.error = error.what();  // only with options that break it (--size 0 is refused earlier)
        }
        inputs.push_back(std::move(input));
    }
    return inputs;
}

std::optional<std::string_view> shippedSceneText(std::string_view path) {
    for (const ShippedScene& shippedScene : shippedShaderScenes()) {
        if (shippedScene.path == path) return shippedScene.text;
    }
    return std::nullopt;
}

}  // namespace shadecheck::verify
