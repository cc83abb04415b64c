// `shadecheck info SCENE`: what a scene contains and which effects it calls for.
#pragma once

#include <CLI/CLI.hpp>

namespace shadecheck::cli {

// Registers the subcommand; its callback sets `exitCode`.
void addInfoCommand(CLI::App& app, int& exitCode);

}  // namespace shadecheck::cli
