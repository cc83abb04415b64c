// Checked file reads and atomic (temporary file, then rename) writes for the EXR and PNG code.
#pragma once

#include <cstddef>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <vector>

namespace shadecheck::image::detail {

// Throws ImageError unless path names an existing, non-empty regular file, so that
// a missing file, a directory or an empty file each get their own one-line reason
// instead of whatever the decoding library makes of them.
void checkInputFile(const std::filesystem::path& path);

// The first maxBytes bytes of the file (all of it by default). Throws ImageError.
std::vector<unsigned char> readFileBytes(
    const std::filesystem::path& path,
    std::size_t maxBytes = std::numeric_limits<std::size_t>::max());

// Calls write with a stream open on a temporary file beside destination, then renames
// the temporary onto destination. On any failure (write throws, the stream goes bad,
// the rename fails) it removes the temporary and throws ImageError naming destination,
// so a reader never sees a partial file. tempPath is the temporary's name, for
// libraries that want one in their messages.
void writeAtomically(
    const std::filesystem::path& destination,
    const std::function<void(std::ofstream& out, const std::filesystem::path& tempPath)>& write);

}  // namespace shadecheck::image::detail
