// Faceting from color steps across the test's primitive boundaries.
#include "compare/faceting.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <span>
#include <vector>

#include "image/aov.h"

namespace shadecheck::compare {

namespace {

using ColorPlanes = std::array<std::span<const float>, 3>;

ColorPlanes colorOf(const image::Frame& frame) {
    return {frame.channel(image::aov::color[0]), frame.channel(image::aov::color[1]),
            frame.channel(image::aov::color[2])};
}

double step(const ColorPlanes& color, std::size_t p, std::size_t q) {
    double largest = 0.0;
    for (const std::span<const float>& c : color) {
        largest = std::max(largest, std::fabs(static_cast<double>(c[p]) - c[q]));
    }
    return largest;
}

}  // namespace

DetectorResult detectFaceting(const DetectorInput& input, const DetectorOptions& options) {
    const int width = input.test.width();
    const int height = input.test.height();
    ColorPlanes ref = colorOf(input.reference);
    ColorPlanes tst = colorOf(input.test);
    std::span<const float> object = input.test.channel(image::aov::objectId);
    std::span<const float> primitive = input.test.channel(image::aov::primitiveId);
    std::vector<std::uint8_t> mask(input.test.pixelCount(), 0);

    auto consider = [&](std::size_t p, std::size_t q) {
        if (!input.eligible(p) || !input.eligible(q)) return;
        if (object[p] != object[q] || primitive[p] == primitive[q]) return;
        // NaN steps compare false and flag nothing; NaN is the verdict's business.
        if (step(tst, p, q) - step(ref, p, q) > options.facetStep) mask[p] = mask[q] = 1;
    };
    for (int y = 0; y < height; ++y) {
        for (int x = 0; x < width; ++x) {
            std::size_t p = static_cast<std::size_t>(y) * width + x;
            if (x + 1 < width) consider(p, p + 1);
            if (y + 1 < height) consider(p, p + static_cast<std::size_t>(width));
        }
    }
    return regionsOf(mask, input, options);
}

}  // namespace shadecheck::compare
