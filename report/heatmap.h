// A heat map of a comparison: each pixel's error on a log scale, artifact regions
// outlined and labelled, and a legend; written as PNG for `compare --heatmap FILE.png`.
#pragma once

#include <cstddef>
#include <filesystem>
#include <vector>

#include "compare/result.h"
#include "image/frame.h"
#include "report/canvas.h"
#include "report/heat_scale.h"

namespace shadecheck::report {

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
Heatmap renderHeatmap(const compare::Result& result, const image::Frame& reference,
                      const image::Frame& test, const HeatmapOptions& options = {});

// The colors of the heat scale's steps, colormap(i / heatmapColorSteps) for i = 0 ..
// heatmapColorSteps (heat_scale.h): what the heat map draws, for a page that draws it too.
std::vector<image::Rgb8> heatmapColorTable();

// The heat area alone, one picture pixel per frame pixel (zoom 1), without outlines,
// labels or legend: for a viewer that scales it and draws those itself (the HTML report).
Heatmap renderHeatArea(const compare::Result& result, const image::Frame& reference, const image::Frame& test,
                       const HeatmapOptions& options = {});

// renderHeatmap written as an 8-bit RGB PNG, atomically: image::ImageError naming png
// when it cannot be written, and then no file (nor a partial one) is left there.
// What writeHeatmap allocates per frame pixel, for a caller's memory budget: the errors
// (double), the canvas and its PNG (RGB, at zoom 1: a frame below the canvas's minimum
// width is enlarged, to a canvas of a fixed size).
inline constexpr std::size_t heatmapBytesPerPixel = sizeof(double) + 3 + 3 + 2;

void writeHeatmap(const compare::Result& result, const image::Frame& reference,
                  const image::Frame& test, const std::filesystem::path& png,
                  const HeatmapOptions& options = {});

}  // namespace shadecheck::report
