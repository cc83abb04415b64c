// Faceting from color steps across the test's primitive boundaries.
#include "compare/faceting.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <map>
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

// The flagged pixels grouped by the test's object: one faceted surface per object, however
// many of its triangle edges step, numbered in scan order of each object's first flagged pixel.
Components byObject(std::span<const std::uint8_t> mask, std::span<const float> object) {
    Components groups{PixelBuffer<int>(mask.size(), -1), 0};
    std::map<float, int> numberOf;
    for (std::size_t i = 0; i < mask.size(); ++i) {
        if (!mask[i]) continue;
        const auto [at, added] = numberOf.try_emplace(object[i], groups.count);
        if (added) ++groups.count;
        groups.labels[i] = at->second;
    }
    return groups;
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

    auto sameObject = [&](std::size_t a, std::size_t b) {
        return input.eligible(b) && object[a] == object[b];
    };
    // p and q adjacent, q = p + stride; before and after: whether p - stride and
    // q + stride exist in the image.
    auto consider = [&](std::size_t p, std::size_t q, std::size_t stride, bool before, bool after) {
        if (!input.eligible(p) || !input.eligible(q)) return;
        if (object[p] != object[q] || primitive[p] == primitive[q]) return;
        const double jump = step(tst, p, q);
        // NaN steps compare false and flag nothing; NaN is the verdict's business.
        if (!(jump - step(ref, p, q) > options.facetStep)) return;
        // The test's own slope on either side: a steep but continuous ramp (Gouraud
        // across a large triangle, any shading over triangles seen edge-on at the
        // silhouette) steps as much next to the edge as across it. Both sides must be
        // on the surface: next to a silhouette a ramp steepens towards the side that is
        // missing (N.L falls fastest at grazing angles), so the one step there is to
        // compare with understates it, and a ramp would pass for a jump.
        if (!before || !after || !sameObject(p, p - stride) || !sameObject(q, q + stride)) return;
        const double slope = std::max(step(tst, p - stride, p), step(tst, q, q + stride));
        if (jump - slope > options.facetStep) mask[p] = mask[q] = 1;
    };
    const auto rowStride = static_cast<std::size_t>(width);
    for (int y = 0; y < height; ++y) {
        for (int x = 0; x < width; ++x) {
            std::size_t p = static_cast<std::size_t>(y) * width + x;
            if (x + 1 < width) consider(p, p + 1, 1, x > 0, x + 2 < width);
            if (y + 1 < height) consider(p, p + rowStride, rowStride, y > 0, y + 2 < height);
        }
    }
    if (std::find(mask.begin(), mask.end(), 1) == mask.end()) return {};  // what regionsOf finds in an empty mask
    return regionsOf(byObject(mask, object), input, options, input.referenceSpecular, input.testSpecular);
}

}  // namespace shadecheck::compare
