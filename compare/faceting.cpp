// Faceting from color steps across the test's primitive boundaries.
#include "compare/faceting.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <map>
#include <optional>
#include <span>
#include <vector>

#include "compare/components.h"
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
// many of its triangle edges step, numbered in scan order of each object's first flagged
// pixel. Labels are written at the flagged pixels only (all within rows), as
// componentsOfSet's.
Components byObject(std::span<const std::uint8_t> mask, std::span<const RowStretch> rows,
                    std::span<const float> object) {
    Components groups{PixelBuffer<int>(mask.size()), 0};
    std::map<float, int> numberOf;
    // The flagged pixels in scan order (eight clear bytes skipped at once), the map asked
    // only when the object changes: flagged pixels come in runs along a triangle's edge.
    std::optional<float> lastObject;
    int lastNumber = 0;
    forEachSet(mask, rows, [&](std::size_t i) {
        if (lastObject != object[i]) {  // a NaN id never equals: asked every time, as before
            const auto [at, added] = numberOf.try_emplace(object[i], groups.count);
            if (added) ++groups.count;
            lastObject = object[i];
            lastNumber = at->second;
        }
        groups.labels[i] = lastNumber;
    });
    return groups;
}

// The pairs to judge, each given to consider(p, q, stride, before, after): with `plain`
// every pair, else only those on a test primitive boundary within one object of eligible
// pixels (found per row, within the rows' eligible stretches, by a loop the compiler
// vectorizes: a few pairs in a hundred), the others being the ones consider rejects
// first. consider only sets flags, so the order of the pairs does not matter.
template <typename Consider>
void forEachPair(const DetectorInput& input, bool plain, Consider consider) {
    const auto width = static_cast<std::size_t>(input.test.width());
    const auto height = static_cast<std::size_t>(input.test.height());
    if (plain) {
        for (std::size_t y = 0; y < height; ++y) {
            for (std::size_t x = 0; x < width; ++x) {
                std::size_t p = y * width + x;
                if (x + 1 < width) consider(p, p + 1, 1, x > 0, x + 2 < width);
                if (y + 1 < height) consider(p, p + width, width, y > 0, y + 2 < height);
            }
        }
        return;
    }
    if (width == 0) return;
    const PixelClass* classes = input.classes.data();
    const float* object = input.test.channel(image::aov::objectId).data();
    const float* primitive = input.test.channel(image::aov::primitiveId).data();
    std::vector<std::uint8_t> pairs(width);
    // The pairs (p, p + stride) for p in [first, last): their flags, then consider for those set.
    auto judge = [&](std::size_t first, std::size_t last, std::size_t stride, auto considerPair) {
        if (first >= last) return;
        std::uint8_t* out = pairs.data();
        const std::size_t count = last - first;
        for (std::size_t x = 0; x < count; ++x) {
            const std::size_t p = first + x, q = p + stride;
            out[x] = DetectorInput::eligibleClass(classes[p]) & DetectorInput::eligibleClass(classes[q]) &
                     (object[p] == object[q]) & (primitive[p] != primitive[q]);
        }
        forEachSet(std::span<const std::uint8_t>(pairs.data(), count), [&](std::size_t x) { considerPair(first + x); });
    };
    for (std::size_t y = 0; y < height; ++y) {
        const std::size_t row = y * width;
        // Both pixels of a pair are eligible, so within their rows' stretches.
        const RowStretch& here = input.eligibleRows[y];
        judge(here.begin, here.end == here.begin ? here.end : here.end - 1, 1, [&](std::size_t p) {
            consider(p, p + 1, 1, p > row, p + 2 < row + width);
        });
        if (y + 1 == height) break;
        const RowStretch& below = input.eligibleRows[y + 1];  // its pixels are p + width
        judge(std::max(here.begin, below.begin - width), std::min(here.end, below.end - width), width,
              [&](std::size_t p) { consider(p, p + width, width, y > 0, y + 2 < height); });
    }
}

}  // namespace

PixelBuffer<std::uint8_t> facetMask(const DetectorInput& input, const DetectorOptions& options, bool plain) {
    ColorPlanes ref = colorOf(input.reference);
    ColorPlanes tst = colorOf(input.test);
    std::span<const float> object = input.test.channel(image::aov::objectId);
    std::span<const float> primitive = input.test.channel(image::aov::primitiveId);
    PixelBuffer<std::uint8_t> mask(input.test.pixelCount(), 0);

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
    forEachPair(input, plain, consider);
    return mask;
}

DetectorResult detectFaceting(const DetectorInput& input, const DetectorOptions& options) {
    const PixelBuffer<std::uint8_t> mask = facetMask(input, options);
    if (!anySet(mask, input.eligibleRows)) return {};  // what regionsOf finds in an empty mask
    const std::span<const float> object = input.test.channel(image::aov::objectId);
    const Components groups = byObject(mask, input.eligibleRows, object);
    const std::vector<std::uint8_t> all(static_cast<std::size_t>(groups.count), 1);
    return regionsOf(groups, all, mask, input, options, input.referenceSpecular, input.testSpecular);
}

}  // namespace shadecheck::compare
