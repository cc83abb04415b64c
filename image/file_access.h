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

// "render.exr.tmp.<pid>.<n>" for destination "render.exr", in folder (default: the
// destination's own): the same folder keeps a rename atomic (one file system); the pid
// keeps two processes apart and the counter two threads of one process.
std::filesystem::path temporaryFor(const std::filesystem::path& destination,
                                   const std::filesystem::path& folder);
std::filesystem::path temporaryFor(const std::filesystem::path& destination);

// Removes path if it is there, ignoring failure: for cleaning up while reporting another.
void removeQuietly(const std::filesystem::path& path);

// image::writeFileAtomically (atomic_file.h) for the image writers: ImageError instead
// of FileError.
void writeAtomically(
    const std::filesystem::path& destination,
    const std::function<void(std::ofstream& out, const std::filesystem::path& tempPath)>& write);

}  // namespace shadecheck::image::detail
