// Reading and writing Frames as OpenEXR files: every channel as 32-bit FLOAT, lossless.
#pragma once

#include <filesystem>
#include <span>

#include "image/frame.h"

namespace shadecheck::image {

// Only lossless choices: the point of our EXRs is bit-exact comparison.
enum class ExrCompression { none, zip };

// Writes every channel as FLOAT and every metadata entry as a string attribute, with
// data window = display window = the frame. Atomic: a temporary file is renamed into
// place, so on failure (ImageError naming path) no partial file is left behind. A frame
// without channels is refused: OpenEXR files need at least one.
void writeExr(const Frame& frame, const std::filesystem::path& path,
              ExrCompression compression = ExrCompression::zip);

// Reads the first part of a scanline or tiled OpenEXR file: every channel as float
// (HALF converts exactly; UINT converts to the nearest float, exact below 2^24) and
// every string attribute into metadata. The frame is the data window; its origin,
// which may be nonzero, is dropped. Channels come back in the file's order, which is
// sorted by name (OpenEXR keeps channel lists sorted), not the writer's order.
// Throws ImageError naming path for anything wrong with the file, including, before
// anything is allocated, a header claiming more pixel data than the file can hold under
// its compression's largest expansion, and DWAA/DWAB compression (lossy, and with no
// such bound).
//
// Decodes on std::thread::hardware_concurrency() threads (the overload: on `threads`,
// at least 1); the result is bit-identical for any thread count.
Frame readExr(const std::filesystem::path& path);
Frame readExr(const std::filesystem::path& path, unsigned threads);

// True if bytes start with OpenEXR's magic number 0x76 0x2f 0x31 0x01.
bool hasExrMagic(std::span<const unsigned char> bytes);

}  // namespace shadecheck::image
