// --shader, --vertex and --interface (verify and report): a user's program to check.
#pragma once

#include <optional>
#include <string>

#include <CLI/CLI.hpp>

#include "cli/scene_options.h"
#include "raster/user_program.h"
#include "verify/scene_reading.h"

namespace shadecheck::cli {

struct ShaderOption {
    std::string shader;           // a user's fragment shader; empty: ours
    std::string vertex;           // its vertex shader; empty: the interface's own
    std::string shaderInterface;  // hw2 or lecture; empty: detected

    void addTo(CLI::App& command);

    // The program when --shader was given (--modes, which does not apply, refused),
    // with the interface choice printed unless quiet. Throws raster::UserShaderError
    // and image::FileError as raster::loadUserProgram does.
    std::optional<raster::UserProgram> load(const CLI::App& command, bool quiet) const;
};

// The scenes a verify or report run reads: the files given, or with a user's program and
// none given, the shader check's shipped set for its interface (verify/shader_scenes.h),
// said unless quiet. Throws CLI::ValidationError when there is neither.
std::vector<verify::SceneInput> scenesToRun(const SceneOptions& parse, const std::vector<std::string>& paths,
                                            const std::optional<raster::UserProgram>& shader, bool quiet);

}  // namespace shadecheck::cli
