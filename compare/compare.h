// Compares a test frame against a reference: statistics, error by cause, artifacts, verdict.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "compare/detector.h"
#include "compare/result.h"
#include "compare/thresholds.h"
#include "image/frame.h"

namespace shadecheck::compare {

enum class DetectorSet { shading, effects };

struct CompareOptions {
    // Channels to compare; empty: the default of channel_selection.h (R, G, B for render
    // frames, else every channel in common).
    std::vector<std::string> channels;
    Thresholds thresholds;
    DetectorOptions detectors;
    // false: statistics and verdict only, no pixel classes or detectors even when the
    // frames carry the layers for them.
    bool explain = true;
    // Threads the comparison may use (0: one per core on frames of 2^18 pixels or more):
    // the statistics' blocks, or with explain the two frames' boundaries, then the
    // detectors beside the statistics (compare.cpp). The Result does not depend on it
    // (error_stats.h); the tests hold it to that.
    unsigned threads = 0;
    // Which regions to look for: shading artifacts (a renderer against a reference), or
    // what traced effects change (trace with effects against trace without).
    DetectorSet detect = DetectorSet::shading;
    // How the frames' primitive ids relate (pixel_classes.h); nullopt: surfaceMatchOf.
    std::optional<SurfaceMatch> surfaces;
    // The relative error the reference's specular term may carry: interior.excess and
    // seam.excess allow each pixel this times its specular value (layer specular.*) as
    // well as the slope (gradient_excess.h). verify sets 5e-7 s: pow(N.H, s) turns an ulp
    // of N.H into s ulp of the lobe (docs/PRECISION.md, section 6). 0: none.
    double specularRelativeError = 0.0;
};

// The reference is the image believed right (idiff's first image), the test the one
// under scrutiny; every statistic is symmetric except the detectors' "missed" versus
// "smeared" and the region energies' "lost" versus "added".
//
// Throws NotComparableError when the sizes differ or the channels do not match
// (channel_selection.h), std::invalid_argument when an option is out of range. Anything
// else about the pixels (NaN, an empty class) is in the Result, never thrown.
// Deterministic: the same frames and options give the same Result, bit for bit.
Result compare(const image::Frame& reference, const image::Frame& test,
               const CompareOptions& options = {});

// What compare() allocates per pixel beside the two frames, at its peak, for a caller's
// memory budget (a bound): with explain, a light-pool detector's two masks, its component
// labels (int) and flood-fill stack (at most a uint32 per pixel), the excess's seam mask
// and the four statistics walks' histogram counters (a uint16 each, error_stats.cpp),
// all at once when there are threads for every task (compare.cpp's tasks), and the
// Result's pixel class byte (its only per-pixel part, resultBytesPerPixel): 20 B, which
// the README's estimates quote. The detectors read luminance from the frames' planes
// (detector.h, Luminance), and statistics alone need no per-pixel memory.
inline constexpr std::size_t workingBytesPerPixel(bool explain) {
    constexpr std::size_t detector = 2 + sizeof(int) + sizeof(std::uint32_t);
    constexpr std::size_t peak = detector + 1 + 4 * sizeof(std::uint16_t) + 1;
    constexpr std::size_t budgeted = 20;
    static_assert(peak <= budgeted);
    return explain ? budgeted : 0;
}
inline constexpr std::size_t resultBytesPerPixel = sizeof(PixelClass);

}  // namespace shadecheck::compare
