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

// image::writeFileAtomically (atomic_file.h) for the image writers: ImageError instead
// of FileError.
void writeAtomically(
    const std::filesystem::path& destination,
    const std::function<void(std::ofstream& out, const std::filesystem::path& tempPath)>& write);

}  // namespace shadecheck::image::detail
