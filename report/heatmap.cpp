// The heat map: its scale, the heat area, artifact outlines; the legend is heatmap_legend.cpp.
#include "report/heatmap.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "image/aov.h"
#include "image/png_io.h"
#include "report/diff_frame.h"
#include "report/heatmap_legend.h"
#include "report/pixel_font.h"

namespace shadecheck::report {

namespace {

using image::Rgb8;

// Below this width the frame is enlarged: 320 pixels hold the legend's title (34
// characters of 6 font pixels) and five tick labels at the smallest text scale.
constexpr int minimumWidth = 320;
// ...but never beyond this height, so a 1x16384 frame does not become 320 x 5 million.
constexpr int maximumZoomedHeight = 4096;
constexpr Rgb8 legendColor{0, 0, 0};

int ceilDiv(int a, int b) { return (a + b - 1) / b; }


Rgb8 colorAt(const std::vector<Rgb8>& table, double t) {
    return table[static_cast<std::size_t>(std::lround(t * heatmapColorSteps))];
}

// Per pixel: covered (A >= 0.5, as pixel_classes.h counts it) in either frame; all
// false when a frame has no A, so that zero error alone then marks the background.
std::vector<bool> coveredInEither(const image::Frame& reference, const image::Frame& test) {
    std::vector<bool> covered(reference.pixelCount(), false);
    if (!reference.hasChannel(image::aov::coverage) || !test.hasChannel(image::aov::coverage)) return covered;
    std::span<const float> a = reference.channel(image::aov::coverage);
    std::span<const float> b = test.channel(image::aov::coverage);
    for (std::size_t i = 0; i < covered.size(); ++i) covered[i] = a[i] >= 0.5f || b[i] >= 0.5f;
    return covered;
}

void drawHeat(Canvas& canvas, const HeatmapLayout& layout, const std::vector<double>& errors,
              const std::vector<bool>& covered, int width, const std::vector<Rgb8>& table) {
    const int z = layout.zoom;
    for (std::size_t i = 0; i < errors.size(); ++i) {
        const int x = static_cast<int>(i % static_cast<std::size_t>(width));
        const int y = static_cast<int>(i / static_cast<std::size_t>(width));
        const double e = errors[i];
        Rgb8 color;
        if (std::isnan(e)) {
            color = image::colormapNanColor;
        } else if (e == 0.0 && !covered[i]) {
            color = heatmapBackgroundColor;
        } else {
            color = colorAt(table, heatPosition(e, layout.scale));
        }
        canvas.fill({x * z, y * z, z, z}, color);
    }
}

struct DetectorStyle {
    const compare::DetectorResult& found;
    Rgb8 color;
    char letter;
};

// The ring just outside the region's box, clamped to the heat area.
Rect ringOf(const compare::Region& region, const HeatmapLayout& layout) {
    const int z = layout.zoom;
    const Rect& area = layout.image;
    const int x0 = std::max(0, region.minX * z - layout.line);
    const int y0 = std::max(0, region.minY * z - layout.line);
    const int x1 = std::min(area.width, (region.maxX + 1) * z + layout.line);
    const int y1 = std::min(area.height, (region.maxY + 1) * z + layout.line);
    return {x0, y0, x1 - x0, y1 - y0};
}

void drawRegions(Canvas& canvas, const HeatmapLayout& layout, const compare::Artifacts& artifacts) {
    // Missed highlights last, so that the headline artifact is on top where boxes overlap.
    const std::vector<DetectorStyle> detectors = {
        {artifacts.smearedLightPool, smearedPoolColor, 'Q'},
        {artifacts.missedLightPool, missedPoolColor, 'P'},
        {artifacts.faceting, facetingColor, 'F'},
        {artifacts.smearedHighlight, smearedHighlightColor, 'S'},
        {artifacts.missedHighlight, missedHighlightColor, 'M'},
    };
    const Rect& area = layout.image;
    canvas.setClip(area);
    for (const DetectorStyle& d : detectors) {
        for (const compare::Region& region : d.found.regions) canvas.outline(ringOf(region, layout), layout.line, d.color);
    }
    // Labels after every outline, so no outline crosses a label's text.
    const int s = layout.textScale;
    for (const DetectorStyle& d : detectors) {
        for (std::size_t j = 0; j < d.found.regions.size(); ++j) {
            const Rect ring = ringOf(d.found.regions[j], layout);
            const std::string text = d.letter + std::to_string(j + 1);
            const int width = textWidth(text, s) + 2 * s;
            const int height = glyphHeight * s + 2 * s;
            int y = ring.y - height;                                  // above the box
            if (y < 0) y = ring.y + ring.height;                      // else below it
            if (y + height > area.height) y = ring.y;                 // else inside
            y = std::clamp(y, 0, std::max(0, area.height - height));
            const int x = std::clamp(ring.x, 0, std::max(0, area.width - width));
            canvas.fill({x, y, width, height}, legendColor);
            drawText(canvas, x + s, y + s, text, s, d.color);
        }
    }
    canvas.resetClip();
}

}  // namespace

Heatmap renderHeatmap(const compare::Result& result, const image::Frame& reference,
                      const image::Frame& test, const HeatmapOptions& options) {
    const std::vector<double> errors = pixelErrors(result, reference, test);
    HeatmapLayout layout;
    layout.scale = heatScale(errors, options);
    layout.zoom = std::max(1, std::min(ceilDiv(minimumWidth, result.width),
                                       maximumZoomedHeight / result.height));
    layout.image = {0, 0, result.width * layout.zoom, result.height * layout.zoom};
    // The legend is at least minimumWidth wide even where the heat area is not (a frame
    // too tall to enlarge); text grows with the width, 5x7 font pixels at 320 wide up to
    // 25x35 from 1600 wide, and lines with the text.
    const int canvasWidth = std::max(layout.image.width, minimumWidth);
    const int s = std::clamp(canvasWidth / minimumWidth, 1, 5);
    layout.textScale = s;
    layout.line = (s + 1) / 2;

    const LegendPlan legend = planLegend(layout.image.height, canvasWidth, s, layout.line);
    layout.colorBar = legend.colorBar;

    Heatmap heatmap{Canvas(canvasWidth, legend.bottom, legendColor), layout};
    Canvas& canvas = heatmap.picture;
    const std::vector<Rgb8> table = heatmapColorTable();
    drawHeat(canvas, layout, errors, coveredInEither(reference, test), result.width, table);
    if (result.artifacts) drawRegions(canvas, layout, *result.artifacts);
    const Rect& bar = layout.colorBar;
    for (int column = 0; column < bar.width; ++column) {
        const double t = bar.width > 1 ? static_cast<double>(column) / (bar.width - 1) : 0.0;
        canvas.fill({bar.x + column, bar.y, 1, bar.height}, colorAt(table, t));
    }
    drawLegend(canvas, legend, layout.scale);
    return heatmap;
}

std::vector<Rgb8> heatmapColorTable() {
    std::vector<Rgb8> table(heatmapColorSteps + 1);
    for (int i = 0; i <= heatmapColorSteps; ++i) {
        table[static_cast<std::size_t>(i)] = image::colormap(static_cast<double>(i) / heatmapColorSteps);
    }
    return table;
}

Heatmap renderHeatArea(const compare::Result& result, const image::Frame& reference, const image::Frame& test,
                       const HeatmapOptions& options) {
    const std::vector<double> errors = pixelErrors(result, reference, test);
    HeatmapLayout layout;
    layout.scale = heatScale(errors, options);
    layout.image = {0, 0, result.width, result.height};
    Heatmap heatmap{Canvas(result.width, result.height, legendColor), layout};
    drawHeat(heatmap.picture, layout, errors, coveredInEither(reference, test), result.width, heatmapColorTable());
    return heatmap;
}

void writeHeatmap(const compare::Result& result, const image::Frame& reference, const image::Frame& test,
                  const std::filesystem::path& png, const HeatmapOptions& options) {
    const Heatmap heatmap = renderHeatmap(result, reference, test, options);
    image::writePngRgb8(heatmap.picture.width(), heatmap.picture.height(), heatmap.picture.levels(), png);
}

}  // namespace shadecheck::report
