// Flood fill with an explicit stack: linear time, no recursion depth limit.
#include "compare/components.h"

#include <algorithm>
#include <cstdint>
#include <limits>
#include <stdexcept>

namespace shadecheck::compare {

namespace {

// linked(i, j): whether set neighbours i and j connect. every: -1 written at every unset
// pixel, else only the set ones' labels (the fill reads labels only where the mask is set).
// rows: the stretches that hold every set pixel.
template <typename Linked>
Components fill(std::span<const std::uint8_t> mask, std::span<const RowStretch> rows, int width, int height, bool every,
                Linked linked) {
    const std::size_t n = static_cast<std::size_t>(width) * height;
    if (mask.size() != n) throw std::invalid_argument("connectedComponents: mask size");
    if (n > std::numeric_limits<std::uint32_t>::max()) throw std::invalid_argument("connectedComponents: too many pixels");
    if (rows.size() != static_cast<std::size_t>(height)) {
        throw std::invalid_argument("connectedComponents: one stretch per row");
    }
    Components result;
    if (every) {
        result.labels.assign(n, -1);
    } else {
        result.labels = PixelBuffer<int>(n);  // unwritten (PixelBuffer)
        forEachSet(mask, rows, [&result](std::size_t i) { result.labels[i] = -1; });
    }
    // Pixel indices fit 32 bits (Frame::maxPixels is 2^25): half the stack's worst case.
    std::vector<std::uint32_t> stack;
    forEachSet(mask, rows, [&](std::size_t start) {
        if (result.labels[start] >= 0) return;
        const int label = result.count++;
        result.labels[start] = label;
        stack.push_back(static_cast<std::uint32_t>(start));
        while (!stack.empty()) {
            std::size_t i = stack.back();
            stack.pop_back();
            int x = static_cast<int>(i % width);
            int y = static_cast<int>(i / width);
            for (int dy = -1; dy <= 1; ++dy) {
                for (int dx = -1; dx <= 1; ++dx) {
                    int nx = x + dx;
                    int ny = y + dy;
                    if (nx < 0 || ny < 0 || nx >= width || ny >= height) continue;
                    std::size_t j = static_cast<std::size_t>(ny) * width + nx;
                    if (mask[j] && result.labels[j] < 0 && linked(i, j)) {
                        result.labels[j] = label;
                        stack.push_back(static_cast<std::uint32_t>(j));
                    }
                }
            }
        }
    });
    return result;
}

Components grouped(std::span<const std::uint8_t> mask, std::span<const float> group, std::span<const RowStretch> rows,
                   int width, int height, bool every) {
    if (group.size() != mask.size()) throw std::invalid_argument("connectedComponents: group size");
    return fill(mask, rows, width, height, every,
                [group](std::size_t i, std::size_t j) { return group[i] == group[j]; });
}

// Every set neighbour connects (a closure, not a function pointer: fill's per-neighbour
// call is then inlined).
constexpr auto anyLink = [](std::size_t, std::size_t) { return true; };

}  // namespace

std::vector<RowStretch> wholeRows(int width, int height) {
    const auto w = static_cast<std::size_t>(width);
    std::vector<RowStretch> rows(static_cast<std::size_t>(std::max(height, 0)));
    for (std::size_t y = 0; y < rows.size(); ++y) rows[y] = {y * w, (y + 1) * w};
    return rows;
}

Components connectedComponents(std::span<const std::uint8_t> mask, int width, int height) {
    return fill(mask, wholeRows(width, height), width, height, true, anyLink);
}

Components connectedComponents(std::span<const std::uint8_t> mask, std::span<const float> group, int width,
                               int height) {
    return grouped(mask, group, wholeRows(width, height), width, height, true);
}

Components componentsOfSet(std::span<const std::uint8_t> mask, int width, int height) {
    return fill(mask, wholeRows(width, height), width, height, false, anyLink);
}

Components componentsOfSet(std::span<const std::uint8_t> mask, std::span<const RowStretch> rows, int width,
                           int height) {
    return fill(mask, rows, width, height, false, anyLink);
}

Components componentsOfSet(std::span<const std::uint8_t> mask, std::span<const float> group, int width, int height) {
    return grouped(mask, group, wholeRows(width, height), width, height, false);
}

Components componentsOfSet(std::span<const std::uint8_t> mask, std::span<const float> group,
                           std::span<const RowStretch> rows, int width, int height) {
    return grouped(mask, group, rows, width, height, false);
}

}  // namespace shadecheck::compare
