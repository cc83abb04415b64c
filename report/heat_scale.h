// The heat map's scale: which errors its colors span (log scale) and its special colors.
#pragma once

#include <optional>
#include <span>

#include "image/colormap.h"

namespace shadecheck::report {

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
// The diffuse and effect regions' outlines (the heat map PNG draws the pools; the effects
// are outlined on the report page only): white and pale violet pools, orange shadows,
// pale green reflections.
inline constexpr image::Rgb8 missedPoolColor{255, 255, 255};      // "P1", ...
inline constexpr image::Rgb8 smearedPoolColor{200, 170, 255};     // "Q1", ...
inline constexpr image::Rgb8 shadowColor{255, 150, 40};           // "D1", ...
inline constexpr image::Rgb8 reflectionColor{170, 255, 170};      // "R1", ...

}  // namespace shadecheck::report
