// An image file's size and channel count, from its header alone: what reading it will
// hold, known before it is read (verify/memory_budget.h).
#pragma once

#include <cstddef>
#include <filesystem>
#include <optional>

namespace shadecheck::image {

struct ImageShape {
    int width = 0;
    int height = 0;
    std::size_t channels = 0;  // the Frame readImage makes: the EXR's channels, or R G B (A)
    // What decoding holds per pixel besides the Frame: a PNG's or JPEG's file bytes and
    // its 8- or 16-bit levels (at most 2 bytes a component each); an EXR's are per chunk.
    std::size_t decodingBytesPerPixel = 0;
};

// The shape of an OpenEXR (first part), PNG or JPEG file; nullopt for anything else or
// anything wrong with it, which readImage then reports in its own words.
std::optional<ImageShape> readImageShape(const std::filesystem::path& path);

}  // namespace shadecheck::image
