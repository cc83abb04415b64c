// Reads the CSE167 scene language (both course dialects plus shadecheck's commands).
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

#include "scenes/scene.h"

namespace shadecheck::scenes {

// The language's limits on `size`: enough for 8K frames, small enough that a typo
// cannot ask for gigabytes of float layers.
inline constexpr int maxImageSide = 16384;
inline constexpr long long maxImagePixels = 1LL << 25;

// Choices the command line makes over the scene's own.
struct ParseOptions {
    std::optional<Dialect> dialect;          // --dialect: overrides detection and `dialect`
    std::optional<int> tessellationLevel;    // --tessellation: overrides `tessellation`
    std::optional<int> width, height;        // --size
    std::optional<float> zNear, zFar;        // otherwise chosen from the scene bounds
};

// Throws SceneError (file:line:column and what was expected) for any malformed input;
// nothing is returned from a scene that failed to parse.
Scene parseSceneFile(const std::filesystem::path& path, const ParseOptions& options = {});

// `sourceName` names the text in errors; `obj` paths are relative to `baseDirectory`.
Scene parseSceneText(std::string_view text, const std::string& sourceName,
                     const std::filesystem::path& baseDirectory, const ParseOptions& options = {});

}  // namespace shadecheck::scenes
