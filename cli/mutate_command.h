// `shadecheck mutate`: plants each catalog shading bug in the rasterizer and checks that `verify` catches it.
#pragma once

#include <CLI/CLI.hpp>

namespace shadecheck::cli {

void addMutateCommand(CLI::App& app, int& exitCode);

}  // namespace shadecheck::cli
