// Error by cause: each pixel is coverage, edge, interior or background.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string_view>
#include <vector>

#include "compare/pixel_buffer.h"
#include "image/frame.h"

namespace shadecheck::compare {

// A pixel's surface in one frame: covered when A >= 0.5 (the pixel centre is on a
// surface; our engines write A = 0 or 1, and a half-covered antialiased pixel counts as
// covered), then identified by (objectID, primID); uncovered pixels are all "background".
// Every class is decided by what each frame shows at the pixel centre (and, for edge,
// its 8 neighbours), never by a whole neighbourhood agreeing: on a dense mesh nearly
// every pixel has another triangle next to it, and it still can be judged.
//
// Two frames of the same mesh (SurfaceMatch::sameMesh: raster M against trace M),
// first match wins:
//   background - covered in neither frame;
//   coverage   - covered in one frame and not the other, or by different objects;
//   interior   - the same object and the same triangle in both: the two engines
//                evaluated the same formula on the same triangle, so they must agree to
//                the implementation budget (docs/PRECISION.md, section 6);
//   seam       - the same object, different triangles: the pixel centre lies on or
//                next to a shared edge and each engine gave it to another side.
// A mesh against the true surface (SurfaceMatch::trueSurface: raster M against trace
// exact), where primitive ids name unrelated things and a mesh's inner edges are not
// edges of the surface:
//   background, coverage as above;
//   edge       - an object or coverage boundary, or a depth discontinuity (a spout in
//                front of a body: Z jumps by more than depthJump of the nearer depth),
//                within one pixel in either frame;
//   interior   - otherwise: the same object's surface in both.
enum class PixelClass : std::uint8_t { interior = 0, edge = 1, coverage = 2, background = 3, seam = 4 };
inline constexpr std::size_t pixelClassCount = 5;

// A frame's classes, row-major, one per pixel. From the plane allocator (PixelBuffer):
// a byte a pixel that a comparison makes and drops each time, which malloc would map
// afresh (and fault in page by page) every time or two.
using PixelClasses = PixelBuffer<PixelClass>;

enum class SurfaceMatch { sameMesh, trueSurface };

// Neighbouring pixels of one continuous surface differ in depth by z * a * tan(theta)
// for a pixel angle a (~0.0016 rad at 640x480, fovy 45) and incidence theta: 5% takes
// theta beyond 88 degrees, the last pixel before a silhouette.
inline constexpr float depthJump = 0.05f;

// trueSurface when exactly one frame says it is the true surface (metadata
// image::aov::shadingKey "exact"), else sameMesh: frames without that metadata (another
// renderer's EXRs) are taken to number the same triangles.
SurfaceMatch surfaceMatchOf(const image::Frame& reference, const image::Frame& test);

// "interior", "edge", "coverage", "background", "seam".
std::string_view toString(PixelClass pixelClass);

// Both frames carry A, objectID and primID (image/aov.h).
bool canClassify(const image::Frame& reference, const image::Frame& test);

// Row-major, one class per pixel. Throws std::invalid_argument unless the frames have
// the same size and canClassify holds. Depth discontinuities need Z in a frame; a frame
// without it has none. threads >= 2: the frame is classified in `threads` parts side by
// side, bands of rows for the true-surface match (the same classes for any count).
PixelClasses classifyPixels(const image::Frame& reference, const image::Frame& test, SurfaceMatch match,
                            unsigned threads = 1);

// The same classes computed the plain way, each pixel from copies of both frames' ids
// and its own 8 neighbours: the reference the tests hold classifyPixels to, bit for bit.
PixelClasses classifyPixelsPlain(const image::Frame& reference, const image::Frame& test, SurfaceMatch match);

}  // namespace shadecheck::compare
