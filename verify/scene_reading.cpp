#include "verify/scene_reading.h"

#include "image/image_error.h"
#include "scenes/scene_error.h"
#include "verify/gates.h"
#include "verify/provenance.h"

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

std::vector<SceneInput> readSceneBatch(const std::vector<std::string>& paths, const scenes::ParseOptions& options) {
    std::vector<SceneInput> inputs;
    for (const std::string& path : paths) {
        SceneInput input{path, std::nullopt, ""};
        try {
            input.scene = readScene(path, options);
        } catch (const scenes::SceneError& error) {
            input.error = error.what();
        } catch (const image::FileError& error) {
            input.error = error.what();
        }
        inputs.push_back(std::move(input));
    }
    return inputs;
}

std::vector<compare::SuiteCase> notRunCases(const SceneInput& input, const std::vector<scenes::ShadingMode>& modes) {
    std::vector<compare::SuiteCase> cases;
    for (scenes::ShadingMode mode : modes) {
        cases.push_back(compare::SuiteCase::notRun(input.path, std::string(scenes::toString(mode)), input.error));
        cases.back().provenance = sceneProvenance(input.path);  // a file that does not parse has bytes too
    }
    return cases;
}

}  // namespace shadecheck::verify
