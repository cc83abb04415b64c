// An 8-bit RGB picture being drawn (the heat map and its legend), with a clip rectangle.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "image/colormap.h"

namespace shadecheck::report {

// Pixels [x, x + width) x [y, y + height), row 0 at the top.
struct Rect {
    int x = 0;
    int y = 0;
    int width = 0;
    int height = 0;
};

class Canvas {
public:
    // Throws std::invalid_argument unless width, height > 0.
    Canvas(int width, int height, image::Rgb8 fill);

    int width() const { return w; }
    int height() const { return h; }

    // Throws std::out_of_range outside the canvas (tests read pixels with it).
    image::Rgb8 at(int x, int y) const;

    // Drawing outside the clip rectangle (initially the whole canvas) does nothing, so
    // labels near an edge are cut off instead of spilling into the legend.
    void set(int x, int y, image::Rgb8 color);
    void fill(const Rect& rect, image::Rgb8 color);
    // The ring of the given thickness just inside rect's border.
    void outline(const Rect& rect, int thickness, image::Rgb8 color);

    void setClip(const Rect& rect) { clip = rect; }
    void resetClip() { clip = {0, 0, w, h}; }

    // Row-major, interleaved R G B: what image::writePngRgb8 takes.
    std::span<const std::uint8_t> levels() const { return rgb; }

private:
    int w;
    int h;
    Rect clip;
    std::vector<std::uint8_t> rgb;
};

}  // namespace shadecheck::report
