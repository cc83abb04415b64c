// `shadecheck verify`: each scene in each shading mode through both engines, compared and gated.
#pragma once

#include <CLI/CLI.hpp>

namespace shadecheck::cli {

void addVerifyCommand(CLI::App& app, int& exitCode);

}  // namespace shadecheck::cli
