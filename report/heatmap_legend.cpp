// Layout and drawing of the heat map's legend.
#include "report/heatmap_legend.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "report/pixel_font.h"

namespace shadecheck::report {

namespace {

constexpr image::Rgb8 textColor{235, 235, 235};
constexpr const char* title = "max |test-ref| (linear), log scale";

}  // namespace

std::vector<LegendTick> legendTicks(const HeatScale& scale) {
    // The 1e-9 (in decades) keeps a computed end such as 1 / 10^4 counting as 1e-4.
    const int first = static_cast<int>(std::ceil(std::log10(scale.minError) - 1e-9));
    const int last = static_cast<int>(std::floor(std::log10(scale.maxError) + 1e-9));
    std::vector<LegendTick> ticks;
    if (last > first) {
        for (int k = first; k <= last; ++k) {
            ticks.push_back({heatPosition(std::pow(10.0, k), scale), "1e" + std::to_string(k)});
        }
        return ticks;
    }
    for (double end : {scale.minError, scale.maxError}) {
        char text[32];
        std::snprintf(text, sizeof text, "%.2g", end);
        ticks.push_back({heatPosition(end, scale), text});
    }
    return ticks;
}

LegendPlan planLegend(int top, int canvasWidth, int textScale, int line) {
    const int s = textScale;
    const int margin = 4 * s;
    LegendPlan p;
    p.textScale = s;
    p.line = line;
    p.titleY = top + margin;
    p.colorBar = {margin, p.titleY + glyphHeight * s + 3 * s, canvasWidth - 2 * margin, 10 * s};
    p.tickY = p.colorBar.y + p.colorBar.height;
    p.tickHeight = 3 * s;
    p.labelY = p.tickY + p.tickHeight + s;
    p.keyY = p.labelY + glyphHeight * s + margin;
    p.keyPitch = glyphHeight * s + 3 * s;

    p.key = {
        {heatmapBackgroundColor, false, "background"},
        {image::colormapNanColor, false, "NaN/inf"},
        {missedHighlightColor, true, "M missed highlight"},
        {smearedHighlightColor, true, "S smeared highlight"},
        {facetingColor, true, "F faceting"},
        {missedPoolColor, true, "P missed light pool"},
        {smearedPoolColor, true, "Q smeared light pool"},
    };
    int x = margin;
    int row = 0;
    for (LegendKeyItem& item : p.key) {
        const int width = glyphHeight * s + 2 * s + textWidth(item.text, s);
        if (x > margin && x + width > canvasWidth - margin) {
            x = margin;
            ++row;
        }
        item.x = x;
        item.row = row;
        x += width + 8 * s;
    }
    p.bottom = p.keyY + (row + 1) * p.keyPitch - 3 * s + margin;
    return p;
}

void drawLegend(Canvas& canvas, const LegendPlan& plan, const HeatScale& scale) {
    const int s = plan.textScale;
    const Rect& bar = plan.colorBar;
    drawText(canvas, bar.x, plan.titleY, title, s, textColor);
    int freeFrom = 0;
    for (const LegendTick& tick : legendTicks(scale)) {
        const int x = bar.x + static_cast<int>(std::lround(tick.t * (bar.width - 1)));
        canvas.fill({x - plan.line / 2, plan.tickY, plan.line, plan.tickHeight}, textColor);
        const int width = textWidth(tick.label, s);
        const int left = std::clamp(x - width / 2, 0, std::max(0, canvas.width() - width));
        if (left < freeFrom) continue;
        drawText(canvas, left, plan.labelY, tick.label, s, textColor);
        freeFrom = left + width + 2 * s;
    }
    for (const LegendKeyItem& item : plan.key) {
        const int y = plan.keyY + item.row * plan.keyPitch;
        const Rect swatch{item.x, y, glyphHeight * s, glyphHeight * s};
        if (item.hollow) {
            canvas.outline(swatch, s, item.color);
        } else {
            canvas.fill(swatch, item.color);
        }
        drawText(canvas, item.x + swatch.width + 2 * s, y, item.text, s, textColor);
    }
}

}  // namespace shadecheck::report
