// idiff's error statistics (mean, RMS, PSNR, max with its pixel, counts over thresholds)
// plus the 99th percentile, over the pixels of a frame pair or of one pixel class.
#pragma once

#include <array>
#include <cstddef>
#include <optional>
#include <ostream>
#include <span>
#include <string>
#include <vector>

#include "compare/pixel_classes.h"
#include "compare/thresholds.h"
#include "image/frame.h"

namespace shadecheck::compare {

// The largest |test - reference| over every measured pixel and channel: the first one
// in scan order (row by row from the top, channels in compared order within a pixel)
// when several are equal, as idiff reports it.
struct MaxError {
    double error = 0.0;
    int x = 0;
    int y = 0;
    std::string channel;
    std::vector<float> reference;  // every compared channel at (x, y), in compared order
    std::vector<float> test;
};

// The first NaN or infinity met in scan order (reference before test within a pixel).
struct NonFiniteValue {
    int x = 0;
    int y = 0;
    std::string channel;
    bool inReference = false;  // else in the test
    float value = 0.0f;
};

// Over N measured pixels and C compared channels, with d = |t - r| per pixel and channel:
//   mean = sum(d) / (N C)              (idiff's "Mean error": per channel, per pixel)
//   rms  = sqrt(sum(d^2) / (N C))      (idiff's "RMS error")
//   psnr = 20 log10(peak / rms)        (idiff's "Peak SNR"); +inf when rms = 0, i.e.
//          when the pixels are identical. peak = max(1, largest |value| of either frame
//          over the measured pixels and compared channels): 1 for images in [0, 1], the
//          data's own peak for HDR values. idiff 2.4.7 does this (measured: a value of 4
//          in either frame raises its PSNR by 20 log10 4, a value of -3 counts as 3,
//          NaN is skipped), though its documentation does not say so
//   p99  = e_(k), k = ceil(0.99 N): the nearest-rank 99th percentile of the per-pixel
//          error e = max over channels of d, with e_(1) <= ... <= e_(N); the smallest
//          value that at least 99% of pixels do not exceed (for N < 100, the maximum)
//   warnPixels, failPixels: pixels that warn / fail by the rules in thresholds.h
//   warnPercent, failPercent = 100 * count / N
// Sums are in double, in scan order, so results are deterministic.
//
// A pixel where any compared value is NaN or infinite in either frame is not measured:
// it is counted in nonFinitePixels and left out of every figure above (idiff instead
// ignores NaN and adds nothing for an infinite difference while reporting max = inf).
// With N = 0 (an empty class, or nothing finite) every figure is nullopt, never zero.
struct ErrorStats {
    std::size_t pixels = 0;           // N: measured pixels
    std::size_t nonFinitePixels = 0;  // left out; pixels + nonFinitePixels = the class size
    std::optional<double> mean;
    std::optional<double> rms;
    std::optional<double> psnr;
    std::optional<double> peak;  // the PSNR's peak value
    std::optional<double> p99;
    std::optional<MaxError> max;
    std::size_t warnPixels = 0;
    std::size_t failPixels = 0;
    std::optional<double> warnPercent;
    std::optional<double> failPercent;
    std::optional<NonFiniteValue> firstNonFinite;

    std::size_t size() const { return pixels + nonFinitePixels; }
};

// Prints "ErrorStats{pixels 16 mean 0.00625 ... max 0.2 @ (2, 2, B)}" for test messages.
std::ostream& operator<<(std::ostream& out, const ErrorStats& stats);

// The compared channels of a frame pair, as planes (see image::Frame).
struct ChannelPlanes {
    int width = 0;
    int height = 0;
    std::vector<std::string> names;
    std::vector<std::span<const float>> reference;  // reference[c] is channel names[c]
    std::vector<std::span<const float>> test;
};

// Throws std::out_of_range (from Frame::channel) when a name is missing from a frame,
// std::invalid_argument when the frames differ in size.
ChannelPlanes planesOf(const image::Frame& reference, const image::Frame& test,
                       const std::vector<std::string>& names);

// Statistics over every pixel. threads: how many threads may share the work (0: one per
// core for frames of 2^18 pixels or more, else the calling thread alone); the result is
// the same, bit for bit, for any count.
ErrorStats measure(const ChannelPlanes& planes, const Thresholds& thresholds, unsigned threads = 0);

// Statistics per pixel class in one pass: result[c] covers the pixels with
// classes[i] == c. classes is row-major and has one entry per pixel.
std::array<ErrorStats, pixelClassCount> measureByClass(const ChannelPlanes& planes,
                                                       const Thresholds& thresholds,
                                                       std::span<const PixelClass> classes,
                                                       unsigned threads = 0);

// measure and measureByClass computed with the plain per-pixel loops (every value tested
// for finiteness, every channel compared on its own): the reference the tests hold the
// fast loops to, bit for bit.
ErrorStats measurePlain(const ChannelPlanes& planes, const Thresholds& thresholds, unsigned threads = 0);
std::array<ErrorStats, pixelClassCount> measureByClassPlain(const ChannelPlanes& planes, const Thresholds& thresholds,
                                                            std::span<const PixelClass> classes, unsigned threads = 0);

// measure(...) and measureByClass(...) in the same two passes over the pixels: the same
// figures, bit for bit (every pixel's sums run in scan order beside each class's). On one
// thread it keeps each pixel's histogram counter (a uint16 per pixel), so that pass 2
// reads those instead of every compared plane; measureClass does too.
struct OverallAndClasses {
    ErrorStats overall;
    std::array<ErrorStats, pixelClassCount> byClass;
};
OverallAndClasses measureOverallAndByClass(const ChannelPlanes& planes, const Thresholds& thresholds,
                                           std::span<const PixelClass> classes, unsigned threads = 0);

// measureByClass(...)[only], measuring only that class: the same figures, bit for bit
// (sums run over the same stretches of the class), for a quarter of the work.
ErrorStats measureClass(const ChannelPlanes& planes, const Thresholds& thresholds, std::span<const PixelClass> classes,
                        PixelClass only, unsigned threads = 0);

}  // namespace shadecheck::compare
