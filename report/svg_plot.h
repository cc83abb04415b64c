// A line plot as a self-contained SVG: series of labelled points on linear or log axes.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace shadecheck::report {

struct PlotPoint {
    double x = 0.0;
    double y = 0.0;
    std::string label;         // drawn beside the point ("16"); may be empty
    bool highlighted = false;  // drawn ringed (e.g. on the Pareto front)
};

struct PlotSeries {
    std::string name;  // in the legend
    std::vector<PlotPoint> points;
    bool dashed = false;   // a guide line (a front, a law) rather than data
    bool markers = true;   // draw each point
};

struct PlotAxes {
    std::string title;
    std::string xLabel;  // with its unit: "raster frame time (ms)"
    std::string yLabel;
    bool logX = true;
    bool logY = true;
    std::string highlightedMeaning;  // legend entry for ringed points; empty: none
};

// The SVG text. Log axes get a tick at each power of ten in range (and at 2 and 5
// between them when fewer than three decades are shown); linear axes get about six
// round ticks. Points that cannot be placed (non-finite, or <= 0 on a log axis) are
// left out and counted in a note under the plot, never moved to the edge silently.
// Throws std::invalid_argument when no point of any series can be placed.
std::string svgPlot(const std::vector<PlotSeries>& series, const PlotAxes& axes);

// Writes svgPlot atomically; throws image::ImageError naming the path.
void writeSvgPlot(const std::vector<PlotSeries>& series, const PlotAxes& axes, const std::filesystem::path& path);

}  // namespace shadecheck::report
