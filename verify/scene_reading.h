// Scenes as verify reads them: parsed, and every `expect` line read with compare's gate
// grammar, so that a bad gate is an error at its word before anything is rendered.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "compare/suite.h"
#include "scenes/parser.h"
#include "scenes/scene.h"

namespace shadecheck::verify {

// Throws scenes::SceneError (file:line:col) for a bad scene or a bad `expect` line.
scenes::Scene readScene(const std::filesystem::path& path, const scenes::ParseOptions& options = {});

// One scene of a batch as read: the scene, or the one line that says why it could not
// be read (file:line:col: message, or the path and the reason).
struct SceneInput {
    std::string path;  // as given
    std::optional<scenes::Scene> scene;
    std::string error;  // set when scene is empty
};

// Every file is read before anything is rendered, so every bad one is known at once.
// A scene that fails to parse or load (scenes::SceneError, image::FileError) is kept
// as its error: a batch goes on without it (issue 14), and its reports say why.
std::vector<SceneInput> readSceneBatch(const std::vector<std::string>& paths, const scenes::ParseOptions& options = {});

// The cases a scene that could not be read stands for: one per mode, each with its
// error, so that a CI system sees the same test names whether the scene parses or not.
std::vector<compare::SuiteCase> notRunCases(const SceneInput& input, const std::vector<scenes::ShadingMode>& modes);

// readScene's check alone, for a scene parsed from text.
void checkExpectations(const scenes::Scene& scene);

}  // namespace shadecheck::verify
