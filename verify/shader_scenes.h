// The shipped scenes of the shader check (scenes/catalog/shader/): what `verify --shader`
// runs when given no scene, chosen so that every student bug of the catalogs
// (raster/user_mutants.h) changes some pixel of one of them.
#pragma once

#include <optional>
#include <span>
#include <string_view>
#include <vector>

#include "raster/user_program.h"
#include "scenes/parser.h"
#include "verify/scene_reading.h"

namespace shadecheck::verify {

// A scene file built into the program (its text embedded at build time, so the command
// needs no source tree), named by its path in the source tree.
struct ShippedScene {
    std::string_view path;  // "scenes/catalog/shader/many-lights.scene"
    std::string_view text;
};

std::span<const ShippedScene> shippedShaderScenes();

// The shipped scenes the interface can express (raster::interfaceRefusal), read as
// readSceneBatch reads files.
std::vector<SceneInput> readShippedShaderScenes(raster::ShaderInterface shaderInterface,
                                                const scenes::ParseOptions& options = {});

// The embedded text of a shipped scene named by its path; nullopt for any other path.
std::optional<std::string_view> shippedSceneText(std::string_view path);

}  // namespace shadecheck::verify
