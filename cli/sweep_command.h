// `shadecheck sweep`: what accuracy costs in time, per shading mode and tessellation level,
// and (with --shininess) the highlight law.
#pragma once

#include <CLI/CLI.hpp>

namespace shadecheck::cli {

void addSweepCommand(CLI::App& app, int& exitCode);

}  // namespace shadecheck::cli
