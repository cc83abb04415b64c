// Command-line options that every scene-reading subcommand shares.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "cli/memory_option.h"
#include "scenes/parser.h"
#include "verify/scene_reading.h"

namespace shadecheck::cli {

struct SceneOptions {
    std::string path;
    std::string dialect;  // "", "hw2" or "hw3"
    std::optional<int> tessellation;
    std::string size;  // "WxH" or ""
    MemoryLimitOption memory;

    // The scene argument and the options below.
    void addTo(CLI::App& command);
    // --dialect, --tessellation, --size and --memory-limit, for commands that read several scenes;
    // without --tessellation for those that take a list of levels.
    void addParseOptionsTo(CLI::App& command, bool withTessellation = true);
    // Throws CLI::ValidationError for a malformed --size.
    scenes::ParseOptions parseOptions() const;
    // verify::readSceneBatch with these options; each scene that could not be read is
    // reported on stderr at once, as its one line (file:line:col: message).
    std::vector<verify::SceneInput> readSceneBatch(const std::vector<std::string>& paths) const;
};

// The words of --modes as shading modes. Throws CLI::ValidationError for another word.
std::vector<scenes::ShadingMode> parseModesOption(const std::vector<std::string>& words);

}  // namespace shadecheck::cli
