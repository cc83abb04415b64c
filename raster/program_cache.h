// Linked programs kept on disk between processes (glGetProgramBinary, glProgramBinary).
#pragma once

#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>

#include "raster/gl_object.h"
#include "raster/shader_source.h"

namespace shadecheck::raster {

// A process that built a program before loads it instead of compiling and linking it
// again. Mesa's own cache keeps the machine code but still runs the GLSL front end, about
// 20 ms a process here (README, "Time"). An entry is named by the SHA-256 of the driver
// (GL_RENDERER, GL_VERSION) and both stages' texts, so an edited shader, a planted
// mutation or another Mesa is a miss. The cache only saves time: an entry that cannot be
// read, or that the driver refuses, is a miss and the program is built from its texts;
// one that cannot be written is skipped. At most maxEntries are written.
class ProgramCache {
public:
    // $SHADECHECK_CACHE_DIR (set but empty: no cache), else $XDG_CACHE_HOME/shadecheck,
    // else $HOME/.cache/shadecheck; the entries go in its programs/ folder.
    static std::optional<std::filesystem::path> directoryFromEnvironment();

    // No directory: every load misses and nothing is stored.
    explicit ProgramCache(std::optional<std::filesystem::path> directory);

    // The program linked from these texts, or an empty object on a miss.
    GlObject load(const StageSources& sources);
    // Writes the linked program's binary for these texts.
    void store(unsigned int program, const StageSources& sources);

    std::size_t loads() const { return loaded; }

    static constexpr std::size_t maxEntries = 4096;
    static constexpr std::size_t maxEntryBytes = std::size_t{64} << 20;

private:
    std::filesystem::path entryPath(const StageSources& sources) const;

    std::optional<std::filesystem::path> folder;  // nullopt when off or the driver has no binary format
    std::string driver;                           // GL_RENDERER and GL_VERSION, part of every entry's name
    std::size_t loaded = 0;
};

}  // namespace shadecheck::raster
