// A comparison as a Frame: signed differences, the error magnitude and the pixel class,
// for `shadecheck compare --diff FILE.exr`.
#pragma once

#include <cstddef>
#include <filesystem>
#include <string_view>
#include <vector>

#include "compare/result.h"
#include "image/frame.h"

namespace shadecheck::report {

inline constexpr std::string_view diffErrorChannel = "error";
inline constexpr std::string_view diffClassChannel = "class";
// Metadata key of the frame diffFrame returns, saying what its channels hold.
inline constexpr std::string_view diffMetadataKey = "shadecheck:diff";

// Per pixel, row-major: e = max over result.channels of |test - reference|, in double
// (the per-pixel error of error_stats.h's p99, and the heat map's value); NaN where a
// compared value is NaN or infinite in either frame, the pixels ErrorStats leaves out.
// Throws std::invalid_argument unless both frames are result.width x result.height and
// carry every compared channel.
std::vector<double> pixelErrors(const compare::Result& result, const image::Frame& reference,
                                const image::Frame& test);

// A frame of result's size with, in this order:
//   - each compared channel under its own name (R, G, B, ...) holding test - reference,
//     so that any EXR viewer shows the signed difference as it is (negative: the test
//     is darker), rounded once to float;
//   - "error": the largest |difference| of those channels, i.e. pixelErrors rounded to
//     float; NaN where pixelErrors is NaN (a non-finite value);
//   - "class": the PixelClass as float (0 interior, 1 edge, 2 coverage, 3 background, 4 seam),
//     only when result has pixel classes;
// and metadata diffMetadataKey describing them. Throws std::invalid_argument as
// pixelErrors does, and when a compared channel is itself named "error" or "class".
image::Frame diffFrame(const compare::Result& result, const image::Frame& reference,
                       const image::Frame& test);

// diffFrame written as a ZIP EXR, atomically. Throws image::ImageError naming path when
// it cannot be written, or when diffFrame refuses the channels (a property of the input
// files, so reported as one).
// What writeDiff allocates per pixel, for a caller's memory budget, comparing
// `channels` channels: the errors (double) and their magnitude (float), the diff frame
// (each channel, error and class, float).
constexpr std::size_t diffBytesPerPixel(std::size_t channels) {
    return sizeof(double) + sizeof(float) + (channels + 2) * sizeof(float);
}

void writeDiff(const compare::Result& result, const image::Frame& reference, const image::Frame& test,
               const std::filesystem::path& path);

}  // namespace shadecheck::report
