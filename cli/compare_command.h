// `shadecheck compare REF TEST`: idiff's statistics and verdict, plus the error by cause.
#pragma once

#include <CLI/CLI.hpp>

namespace shadecheck::cli {

// Registers the subcommand; its callback sets `exitCode` from the verdict (0/1/2).
void addCompareCommand(CLI::App& app, int& exitCode);

}  // namespace shadecheck::cli
