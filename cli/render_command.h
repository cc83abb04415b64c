// `shadecheck render SCENE --engine raster|trace ...`: one frame to EXR (and PNG).
#pragma once

#include <CLI/CLI.hpp>

namespace shadecheck::cli {

// Registers the subcommand; its callback sets `exitCode`.
void addRenderCommand(CLI::App& app, int& exitCode);

}  // namespace shadecheck::cli
