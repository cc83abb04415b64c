// Scenes as verify reads them: parsed, and every `expect` line read with compare's gate
// grammar, so that a bad gate is an error at its word before anything is rendered.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "scenes/parser.h"
#include "scenes/scene.h"

namespace shadecheck::verify {

// Throws scenes::SceneError (file:line:col) for a bad scene or a bad `expect` line.
scenes::Scene readScene(const std::filesystem::path& path, const scenes::ParseOptions& options = {});

// Every file is read before anything is rendered: a typo in the last fails the run at once.
std::vector<scenes::Scene> readScenes(const std::vector<std::string>& paths, const scenes::ParseOptions& options = {});

// readScene's check alone, for a scene parsed from text.
void checkExpectations(const scenes::Scene& scene);

}  // namespace shadecheck::verify
