// Pixel access and rectangle drawing on an 8-bit RGB canvas.
#include "report/canvas.h"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace shadecheck::report {

Canvas::Canvas(int width, int height, image::Rgb8 fill) : w(width), h(height), clip{0, 0, width, height} {
    if (width <= 0 || height <= 0) {
        throw std::invalid_argument("Canvas: size " + std::to_string(width) + "x" +
                                    std::to_string(height) + " is not positive");
    }
    rgb.resize(static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 3);
    for (std::size_t i = 0; i < rgb.size(); i += 3) std::copy(fill.begin(), fill.end(), rgb.begin() + i);
}

image::Rgb8 Canvas::at(int x, int y) const {
    if (x < 0 || y < 0 || x >= w || y >= h) {
        throw std::out_of_range("Canvas::at(" + std::to_string(x) + ", " + std::to_string(y) +
                                ") outside " + std::to_string(w) + "x" + std::to_string(h));
    }
    const std::size_t i = (static_cast<std::size_t>(y) * w + x) * 3;
    return {rgb[i], rgb[i + 1], rgb[i + 2]};
}

void Canvas::set(int x, int y, image::Rgb8 color) {
    if (x < clip.x || y < clip.y || x >= clip.x + clip.width || y >= clip.y + clip.height) return;
    if (x < 0 || y < 0 || x >= w || y >= h) return;
    const std::size_t i = (static_cast<std::size_t>(y) * w + x) * 3;
    std::copy(color.begin(), color.end(), rgb.begin() + static_cast<std::ptrdiff_t>(i));
}

void Canvas::fill(const Rect& rect, image::Rgb8 color) {
    // Clipping first keeps a huge rectangle from costing more than the canvas.
    const int x0 = std::max({rect.x, clip.x, 0});
    const int y0 = std::max({rect.y, clip.y, 0});
    const int x1 = std::min({rect.x + rect.width, clip.x + clip.width, w});
    const int y1 = std::min({rect.y + rect.height, clip.y + clip.height, h});
    for (int y = y0; y < y1; ++y) {
        for (int x = x0; x < x1; ++x) set(x, y, color);
    }
}

void Canvas::outline(const Rect& rect, int thickness, image::Rgb8 color) {
    const int t = std::min({thickness, rect.width, rect.height});
    if (t <= 0) return;
    fill({rect.x, rect.y, rect.width, t}, color);                               // top
    fill({rect.x, rect.y + rect.height - t, rect.width, t}, color);             // bottom
    fill({rect.x, rect.y, t, rect.height}, color);                              // left
    fill({rect.x + rect.width - t, rect.y, t, rect.height}, color);             // right
}

}  // namespace shadecheck::report
