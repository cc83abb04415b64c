// A heat map of a comparison: each pixel's error on a log scale, artifact regions
// outlined and labelled, and a legend; written as PNG for `compare --heatmap FILE.png`.
#pragma once

#include <filesystem>
#include <optional>
#include <span>

#include "compare/canvas.h"
#include "compare/result.h"
#include "image/colormap.h"
#include "image/frame.h"

namespace shadecheck::compare {

// The scale's ends, in the units of the compared channels (linear |test - reference|).
// Automatic by default: maxError = the smallest power of ten >= the largest finite pixel
// error (1 when there is none, or it is 0), minError = maxError / 10^4, four decades,
// enough to tell an implementation error (~1e-5) from a Gouraud artifact (~1e-1). With
// only minError given, maxError is automatic but at least minError * 10^4.
struct HeatmapOptions {
    std::optional<double> minError;
    std::optional<double> maxError;
};

// Throws std::invalid_argument naming the field unless each given end is finite and
// > 0 and, when both are given, minError < maxError.
void validate(const HeatmapOptions& options);

struct HeatScale {
    double minError = 1e-4;
    double maxError = 1.0;
};

// The scale for these pixel errors (pixelErrors of diff_frame.h; NaN ones are skipped).
HeatScale heatScale(std::span<const double> errors, const HeatmapOptions& options = {});

// Where an error falls on the scale, 0..1:
//   t = (log10 e - log10 minError) / (log10 maxError - log10 minError), clamped,
// so every decade gets the same share of the colormap; e <= minError (0 included) gives 0.
double heatPosition(double error, const HeatScale& scale);

// A pixel of error e is drawn colormap(round(t * heatmapColorSteps) / heatmapColorSteps)
// with t = heatPosition(e): a table of 1025 colors computed once instead of once per
// pixel, whose neighbours differ by at most 2 levels in any channel (invisible).
inline constexpr int heatmapColorSteps = 1024;

// Pixels with nothing to show: error exactly 0 and no surface, i.e. uncovered (A < 0.5)
// in both frames when both carry A: class background and the uncovered side of the edge
// band, while a zero-error surface keeps the map's darkest color. Without A, every
// zero-error pixel. Dark neutral grey (OKLab L 0.37), unlike the map's saturated colors.
inline constexpr image::Rgb8 heatmapBackgroundColor{64, 64, 64};
// Non-finite pixels (NaN or infinity in either frame): image::colormapNanColor (magenta).
// Artifact outlines, one color per detector: cold hues the map never reaches (each is
// at least 0.18 from every map color in OKLab, the grey 0.11, magenta 0.24).
inline constexpr image::Rgb8 missedHighlightColor{0, 255, 255};  // cyan, labels "M1", ...
inline constexpr image::Rgb8 smearedHighlightColor{64, 255, 64}; // green, "S1", ...
inline constexpr image::Rgb8 facetingColor{64, 128, 255};        // blue, "F1", ...

// Where things are on the picture, for tests and for callers that crop it.
struct HeatmapLayout {
    // Frame pixel (x, y) is the zoom x zoom block with top-left (x * zoom, y * zoom): small
    // frames are enlarged to about 320 pixels wide so that the legend fits and can be read.
    int zoom = 1;
    int textScale = 1;  // font pixels are textScale x textScale canvas pixels
    int line = 1;       // outline thickness
    Rect image;         // the heat area: (0, 0, width * zoom, height * zoom)
    Rect colorBar;      // in the legend below it: colormap(0) at the left, (1) at the right
    HeatScale scale;
};

struct Heatmap {
    Canvas picture;
    HeatmapLayout layout;
};

// The picture: the heat area at the top left; under it, on black, the legend (title
// "max |test-ref| (linear), log scale", the color bar with a tick and label per power of
// ten, e.g. "1e-3", or the scale's ends when fewer than two decades fall inside it; a
// key of the special colors and the detectors). Each region of result.artifacts is
// outlined by the ring of `line` pixels just outside its bounding box (moved inside where
// the box touches the image's edge), in its detector's color, and labelled with its
// detector's letter and number in scan order ("M1", "S2", "F1") above its top-left
// corner (below or inside when there is no room). Throws std::invalid_argument for bad
// options or frames that do not match the result (pixelErrors).
Heatmap renderHeatmap(const Result& result, const image::Frame& reference,
                      const image::Frame& test, const HeatmapOptions& options = {});

// renderHeatmap written as an 8-bit RGB PNG, atomically: image::ImageError naming png
// when it cannot be written, and then no file (nor a partial one) is left there.
void writeHeatmap(const Result& result, const image::Frame& reference,
                  const image::Frame& test, const std::filesystem::path& png,
                  const HeatmapOptions& options = {});

}  // namespace shadecheck::compare
