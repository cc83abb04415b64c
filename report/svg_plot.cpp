// SVG line plots: axes, ticks, series, labels, legend.
#include "report/svg_plot.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "image/atomic_file.h"
#include "report/markup.h"

namespace shadecheck::report {

namespace {

// Plot area inside a 900 x 600 canvas: room for tick labels left and below, the
// legend at the right.
constexpr double canvasWidth = 900, canvasHeight = 600;
constexpr double left = 90, right = 700, top = 50, bottom = 520;

// Distinct colours that stay apart for the common colour-vision deficiencies.
constexpr const char* palette[] = {"#0072b2", "#d55e00", "#009e73", "#cc79a7", "#e69f00", "#56b4e9", "#000000"};

std::string num(double v) {
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%.1f", v);
    return buffer;
}

std::string tickText(double v) {
    char buffer[32];
    double exponent = std::log10(std::abs(v));
    if (v != 0.0 && (exponent >= 4 || exponent < -2) && std::abs(exponent - std::round(exponent)) < 1e-9) {
        std::snprintf(buffer, sizeof buffer, "1e%d", static_cast<int>(std::round(exponent)));
    } else {
        std::snprintf(buffer, sizeof buffer, "%g", v);
    }
    return buffer;
}

struct Axis {
    bool log = true;
    double lo = 0.0, hi = 1.0;  // in value space (log10 of it for a log axis)
    double from = 0.0, to = 1.0;  // pixel range

    bool placeable(double v) const { return std::isfinite(v) && (!log || v > 0.0); }
    double at(double v) const {
        double t = ((log ? std::log10(v) : v) - lo) / (hi - lo);
        return from + t * (to - from);
    }
};

// Range of the placeable values, widened so that points sit inside the frame: a log
// axis to whole decades, a linear one by 5% each side.
Axis makeAxis(bool log, std::vector<double> values, double from, double to) {
    Axis axis{log, 0, 1, from, to};
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    for (double v : values) {
        double s = log ? std::log10(v) : v;
        lo = std::min(lo, s);
        hi = std::max(hi, s);
    }
    if (log) {
        lo = std::floor(lo);
        hi = std::ceil(hi);
        if (hi - lo < 1) hi = lo + 1;
    } else {
        double pad = hi > lo ? 0.05 * (hi - lo) : std::max(1.0, std::abs(lo)) * 0.5;
        lo -= pad;
        hi += pad;
    }
    axis.lo = lo;
    axis.hi = hi;
    return axis;
}

std::vector<double> ticks(const Axis& axis) {
    std::vector<double> out;
    if (axis.log) {
        bool subdivide = axis.hi - axis.lo < 3;
        for (int e = static_cast<int>(axis.lo); e <= static_cast<int>(axis.hi); ++e) {
            for (double m : subdivide ? std::vector<double>{1, 2, 5} : std::vector<double>{1}) {
                double v = m * std::pow(10.0, e);
                double s = std::log10(v);
                if (s >= axis.lo - 1e-9 && s <= axis.hi + 1e-9) out.push_back(v);
            }
        }
        return out;
    }
    double span = axis.hi - axis.lo;
    double step = std::pow(10.0, std::floor(std::log10(span / 6)));
    for (double m : {1.0, 2.0, 5.0, 10.0}) {
        if (span / (step * m) <= 7) {
            step *= m;
            break;
        }
    }
    for (double v = std::ceil(axis.lo / step) * step; v <= axis.hi + 1e-9 * span; v += step) {
        out.push_back(std::abs(v) < 1e-12 * span ? 0.0 : v);
    }
    return out;
}

}  // namespace

std::string svgPlot(const std::vector<PlotSeries>& series, const PlotAxes& axes) {
    std::vector<double> xs, ys;
    std::size_t unplaced = 0;
    Axis probeX{axes.logX}, probeY{axes.logY};
    for (const PlotSeries& s : series) {
        for (const PlotPoint& p : s.points) {
            if (probeX.placeable(p.x) && probeY.placeable(p.y)) {
                xs.push_back(p.x);
                ys.push_back(p.y);
            } else {
                ++unplaced;
            }
        }
    }
    if (xs.empty()) throw std::invalid_argument("plot '" + axes.title + "': no point can be placed on its axes");
    const Axis x = makeAxis(axes.logX, xs, left, right);
    const Axis y = makeAxis(axes.logY, ys, bottom, top);

    std::ostringstream svg;
    svg << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << canvasWidth << "\" height=\"" << canvasHeight
        << "\" viewBox=\"0 0 " << canvasWidth << " " << canvasHeight << "\" font-family=\"sans-serif\" font-size=\"14\">\n";
    svg << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
    svg << "<text x=\"" << num((left + right) / 2) << "\" y=\"30\" text-anchor=\"middle\" font-size=\"18\">"
        << escapeMarkup(axes.title) << "</text>\n";
    // Grid and ticks.
    for (double v : ticks(x)) {
        double px = x.at(v);
        svg << "<line x1=\"" << num(px) << "\" y1=\"" << num(top) << "\" x2=\"" << num(px) << "\" y2=\"" << num(bottom)
            << "\" stroke=\"#e0e0e0\"/>\n";
        svg << "<text x=\"" << num(px) << "\" y=\"" << num(bottom + 20) << "\" text-anchor=\"middle\">" << tickText(v)
            << "</text>\n";
    }
    for (double v : ticks(y)) {
        double py = y.at(v);
        svg << "<line x1=\"" << num(left) << "\" y1=\"" << num(py) << "\" x2=\"" << num(right) << "\" y2=\"" << num(py)
            << "\" stroke=\"#e0e0e0\"/>\n";
        svg << "<text x=\"" << num(left - 8) << "\" y=\"" << num(py + 5) << "\" text-anchor=\"end\">" << tickText(v)
            << "</text>\n";
    }
    svg << "<rect x=\"" << num(left) << "\" y=\"" << num(top) << "\" width=\"" << num(right - left) << "\" height=\""
        << num(bottom - top) << "\" fill=\"none\" stroke=\"black\"/>\n";
    svg << "<text x=\"" << num((left + right) / 2) << "\" y=\"" << num(bottom + 48) << "\" text-anchor=\"middle\">"
        << escapeMarkup(axes.xLabel) << (axes.logX ? " [log]" : "") << "</text>\n";
    svg << "<text transform=\"translate(24," << num((top + bottom) / 2) << ") rotate(-90)\" text-anchor=\"middle\">"
        << escapeMarkup(axes.yLabel) << (axes.logY ? " [log]" : "") << "</text>\n";

    // Series: line, markers, labels; legend entries at the right.
    double legendY = top + 10;
    for (std::size_t i = 0; i < series.size(); ++i) {
        const PlotSeries& s = series[i];
        const char* colour = palette[i % std::size(palette)];
        std::string path;
        for (const PlotPoint& p : s.points) {
            if (!x.placeable(p.x) || !y.placeable(p.y)) continue;
            path += (path.empty() ? "M" : " L") + num(x.at(p.x)) + " " + num(y.at(p.y));
        }
        if (!path.empty()) {
            svg << "<path d=\"" << path << "\" fill=\"none\" stroke=\"" << colour << "\" stroke-width=\"2\""
                << (s.dashed ? " stroke-dasharray=\"6 4\"" : "") << "/>\n";
        }
        for (const PlotPoint& p : s.points) {
            if (!x.placeable(p.x) || !y.placeable(p.y)) continue;
            double px = x.at(p.x), py = y.at(p.y);
            if (s.markers) {
                svg << "<circle cx=\"" << num(px) << "\" cy=\"" << num(py) << "\" r=\"4\" fill=\"" << colour << "\"/>\n";
            }
            if (p.highlighted) {
                svg << "<circle cx=\"" << num(px) << "\" cy=\"" << num(py)
                    << "\" r=\"8\" fill=\"none\" stroke=\"black\" stroke-width=\"1.5\"/>\n";
            }
            if (!p.label.empty()) {
                svg << "<text x=\"" << num(px + 7) << "\" y=\"" << num(py - 7) << "\" font-size=\"12\" fill=\"" << colour
                    << "\">" << escapeMarkup(p.label) << "</text>\n";
            }
        }
        svg << "<line x1=\"715\" y1=\"" << num(legendY) << "\" x2=\"745\" y2=\"" << num(legendY) << "\" stroke=\""
            << colour << "\" stroke-width=\"2\"" << (s.dashed ? " stroke-dasharray=\"6 4\"" : "") << "/>\n";
        svg << "<text x=\"752\" y=\"" << num(legendY + 5) << "\">" << escapeMarkup(s.name) << "</text>\n";
        legendY += 24;
    }
    if (!axes.highlightedMeaning.empty()) {
        svg << "<circle cx=\"730\" cy=\"" << num(legendY) << "\" r=\"8\" fill=\"none\" stroke=\"black\" stroke-width=\"1.5\"/>\n";
        svg << "<text x=\"752\" y=\"" << num(legendY + 5) << "\">" << escapeMarkup(axes.highlightedMeaning) << "</text>\n";
    }
    if (unplaced > 0) {
        svg << "<text x=\"" << num(left) << "\" y=\"" << num(canvasHeight - 12) << "\" font-size=\"12\">" << unplaced
            << " point" << (unplaced == 1 ? "" : "s") << " not shown (zero or not finite on a log axis)</text>\n";
    }
    svg << "</svg>\n";
    return svg.str();
}

void writeSvgPlot(const std::vector<PlotSeries>& series, const PlotAxes& axes, const std::filesystem::path& path) {
    std::string text = svgPlot(series, axes);
    image::writeTextFileAtomically(path, text);
}

}  // namespace shadecheck::report
