// PNG out for looking at renders; EXR, PNG or JPEG in, told apart by their first bytes.
#pragma once

#include <cstdint>
#include <filesystem>
#include <span>
#include <vector>

#include "image/frame.h"

namespace shadecheck::image {

// Writes channels R, G, B as 8-bit RGB, level = round(clamp(v, 0, 1) * 255) with halves
// rounded up, computed exactly (in double); NaN is written as 0 (so it never passes for
// a bright value), -inf as 0, +inf as 255. No alpha, no gamma or tone mapping: PNG is
// for looking, EXR holds the data. Atomic like writeExr. Throws ImageError naming path
// if R, G or B is missing or writing fails.
void writePng(const Frame& frame, const std::filesystem::path& path);

// Writes ready-made 8-bit levels (rows from the top, pixels interleaved R G B) as they
// are, atomically: for pictures drawn in 8 bits, such as heat maps. Throws
// std::invalid_argument unless width, height > 0 and rgb holds width * height * 3
// levels; ImageError naming path if writing fails.
void writePngRgb8(int width, int height, std::span<const std::uint8_t> rgb,
                  const std::filesystem::path& path);

// The bytes of the PNG file writePngRgb8 writes, in memory: for documents that inline
// their pictures (the HTML report's data: URIs). Throws std::invalid_argument as
// writePngRgb8 does, std::runtime_error if encoding fails.
std::vector<std::uint8_t> encodePngRgb8(int width, int height, std::span<const std::uint8_t> rgb);

// The same levels as a baseline JPEG of the given quality (1..100), lossy: for pictures
// only looked at, such as the report's animation frames. Throws as encodePngRgb8 does,
// and std::invalid_argument for a quality outside 1..100.
std::vector<std::uint8_t> encodeJpegRgb8(int width, int height, std::span<const std::uint8_t> rgb, int quality);

// Reads an OpenEXR file (via readExr), a PNG or a JPEG, recognized by magic number,
// not by extension. PNG and JPEG give channels R, G, B (R = G = B for greyscale) and A
// if the file has alpha, each exactly level / 255 (level / 65535 for 16-bit PNGs):
// no gamma is undone. Throws ImageError naming path for anything wrong with the file,
// including a PNG that does not end with its IEND chunk (a cut file).
Frame readImage(const std::filesystem::path& path);

}  // namespace shadecheck::image
