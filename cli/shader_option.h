// --shader, --vertex and --interface (verify and report): a user's program to check.
#pragma once

#include <optional>
#include <string>

#include <CLI/CLI.hpp>

#include "raster/user_program.h"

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

}  // namespace shadecheck::cli
