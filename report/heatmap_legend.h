// The heat map's legend: title, the color bar's ticks and labels, the key of its colors.
#pragma once

#include <string>
#include <vector>

#include "report/canvas.h"
#include "report/heat_scale.h"

namespace shadecheck::report {

// A tick at position t (0..1) along the color bar.
struct LegendTick {
    double t = 0.0;
    std::string label;
};

// One tick per power of ten inside the scale, labelled "1e-3", "1e0", "1e2"; when fewer
// than two decades fall inside, the scale's two ends instead, labelled "%.2g" ("0.002").
std::vector<LegendTick> legendTicks(const HeatScale& scale);

// A key entry: a swatch (filled, or hollow for an outline color) and its words.
struct LegendKeyItem {
    image::Rgb8 color;
    bool hollow = false;
    std::string text;
    int x = 0;    // canvas column of the swatch
    int row = 0;  // key row, 0 first
};

// Where the legend's parts go, for a legend starting at canvas row `top`. All sizes
// are multiples of the text scale s: margins 4s, the bar 10s high, text 7s.
struct LegendPlan {
    int textScale = 1;
    int line = 1;  // tick mark width
    int titleY = 0;
    Rect colorBar;
    int tickY = 0;
    int tickHeight = 0;
    int labelY = 0;
    std::vector<LegendKeyItem> key;  // flowed into rows that fit the width
    int keyY = 0;
    int keyPitch = 0;
    int bottom = 0;  // the canvas height the legend needs
};

LegendPlan planLegend(int top, int canvasWidth, int textScale, int line);

// Everything but the bar's colors, which the caller fills (it owns the color table):
// the title, tick marks and labels (a label that would touch the one before is left
// out, every tick mark is drawn) and the key.
void drawLegend(Canvas& canvas, const LegendPlan& plan, const HeatScale& scale);

}  // namespace shadecheck::report
