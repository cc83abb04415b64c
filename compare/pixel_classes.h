// Error by cause: each pixel is coverage, edge, interior or background.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string_view>
#include <vector>

#include "image/frame.h"

namespace shadecheck::compare {

// A pixel's surface in one frame: covered when A >= 0.5 (the pixel centre is on a
// surface; our engines write A = 0 or 1, and a half-covered antialiased pixel counts as
// covered), then identified by (objectID, primID); uncovered pixels are all "background".
//
// Classes, first match wins:
//   coverage   - covered in one frame and not the other, or covered in both by
//                different objects;
//   edge       - within one pixel of a primitive or coverage boundary in either frame:
//                some 8-neighbour (inside the image) has another surface than the pixel
//                in that frame. A straight boundary between two columns therefore gives
//                an edge band two pixels wide, one on each side: rasterization and ray
//                hits legitimately disagree about which triangle owns those pixels;
//   background - covered in neither frame (and not edge): no shading happens there, so
//                it is kept out of interior, whose statistics would otherwise be diluted
//                by zero-error pixels (half a frame of background would halve its mean
//                and turn its p99 into a p98 of the surface);
//   interior   - covered in both by the same object, same triangle in the whole 3x3
//                neighbourhood in both frames: where a shading bug shows.
enum class PixelClass : std::uint8_t { interior = 0, edge = 1, coverage = 2, background = 3 };
inline constexpr std::size_t pixelClassCount = 4;

// "interior", "edge", "coverage", "background".
std::string_view toString(PixelClass pixelClass);

// Both frames carry A, objectID and primID (image/aov.h).
bool canClassify(const image::Frame& reference, const image::Frame& test);

// Row-major, one class per pixel. Throws std::invalid_argument unless the frames have
// the same size and canClassify holds.
std::vector<PixelClass> classifyPixels(const image::Frame& reference, const image::Frame& test);

}  // namespace shadecheck::compare
