// Output files written whole or not at all: a temporary file beside the destination,
// then a rename, so a reader never sees a partial file.
#pragma once

#include <filesystem>
#include <fstream>
#include <functional>
#include <string_view>

#include "image/image_error.h"

namespace shadecheck::image {

// Calls write with a stream open on a temporary file beside destination, then renames
// the temporary onto destination. On any failure (write throws, the stream goes bad,
// the rename fails) it removes the temporary and throws FileError naming destination.
// tempPath is the temporary's name, for libraries that want one in their messages.
void writeFileAtomically(
    const std::filesystem::path& destination,
    const std::function<void(std::ofstream& out, const std::filesystem::path& tempPath)>& write);

// writeFileAtomically of a text (JSON, XML, SVG, HTML, CSV).
void writeTextFileAtomically(const std::filesystem::path& destination, std::string_view text);

}  // namespace shadecheck::image
