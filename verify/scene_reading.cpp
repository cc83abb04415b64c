#include "verify/scene_reading.h"

#include "verify/gates.h"

namespace shadecheck::verify {

void checkExpectations(const scenes::Scene& scene) {
    // expectedGates reads every line whatever its mode, and throws at the first bad word.
    (void)expectedGates(scene, scenes::ShadingMode::phong);
}

scenes::Scene readScene(const std::filesystem::path& path, const scenes::ParseOptions& options) {
    scenes::Scene scene = scenes::parseSceneFile(path, options);
    checkExpectations(scene);
    return scene;
}

std::vector<scenes::Scene> readScenes(const std::vector<std::string>& paths, const scenes::ParseOptions& options) {
    std::vector<scenes::Scene> scenes;
    for (const std::string& path : paths) scenes.push_back(readScene(path, options));
    return scenes;
}

}  // namespace shadecheck::verify
