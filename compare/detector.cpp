// Shared detector machinery: input planes, option checks, and regions from a mask.
#include "compare/detector.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <string>

#include "compare/components.h"
#include "image/aov.h"

namespace shadecheck::compare {

namespace {

// A frame's id planes, looked up once rather than per pixel.
struct IdPlanes {
    std::span<const float> coverage, object, primitive;

    explicit IdPlanes(const image::Frame& frame)
        : coverage(frame.channel(image::aov::coverage)),
          object(frame.channel(image::aov::objectId)),
          primitive(frame.channel(image::aov::primitiveId)) {}

    // An id equal to one of the last two added is not added again: the region's ids are
    // sorted and made unique at the end anyway, and neighbours mostly share their triangle
    // (the two frames' ids alternate, hence two).
    void addTo(std::vector<PrimitiveId>& ids, std::size_t i) const {
        if (coverage[i] < 0.5f) return;  // background has no primitive (pixel_classes.h)
        const PrimitiveId id{static_cast<int>(object[i]), static_cast<int>(primitive[i])};
        const std::size_t n = ids.size();
        if ((n >= 1 && ids[n - 1] == id) || (n >= 2 && ids[n - 2] == id)) return;
        ids.push_back(id);
    }
};

// regionsOf's walk: forEachLabelled(visit) calls visit(i) for every pixel with a label,
// in scan order.
template <typename ForEachLabelled>
DetectorResult regionsOfLabelled(const Components& components, std::span<const std::uint8_t> kept,
                                 ForEachLabelled forEachLabelled, const DetectorInput& input,
                                 const DetectorOptions& options, const Luminance& reference, const Luminance& test);

}  // namespace

void validate(const DetectorOptions& o) {
    auto positive = [](double v, const char* name) {
        if (!std::isfinite(v) || v <= 0.0) {
            throw std::invalid_argument(std::string(name) + " must be finite and > 0, got " +
                                        std::to_string(v));
        }
    };
    positive(o.highlightThreshold, "highlight threshold");
    positive(o.facetStep, "facet step");
    positive(o.poolThreshold, "light pool threshold");
    positive(o.effectThreshold, "effect threshold");
    if (!(o.highlightRatio > 0.0 && o.highlightRatio < 1.0)) {
        throw std::invalid_argument("highlight ratio must be in (0, 1), got " +
                                    std::to_string(o.highlightRatio));
    }
    if (o.minRegionPixels < 1) throw std::invalid_argument("minimum region size must be >= 1");
}

Luminance::Luminance(const image::Frame& frame, const std::array<std::string_view, 3>& layer) {
    if (!frame.hasChannel(layer[0]) || !frame.hasChannel(layer[1]) || !frame.hasChannel(layer[2])) return;
    r = frame.channel(layer[0]);
    g = frame.channel(layer[1]);
    b = frame.channel(layer[2]);
}

double peakSpecularLuminance(const image::Frame& frame) {
    std::span<const float> a = frame.channel(image::aov::coverage);
    std::span<const float> r = frame.channel(image::aov::specular[0]);
    std::span<const float> g = frame.channel(image::aov::specular[1]);
    std::span<const float> b = frame.channel(image::aov::specular[2]);
    double peak = 0.0;
    for (std::size_t i = 0; i < a.size(); ++i) {
        if (a[i] >= 0.5f) peak = std::max(peak, specularLuminance(r[i], g[i], b[i]));
    }
    return peak;
}

std::ostream& operator<<(std::ostream& out, const Region& r) {
    out << "Region{(" << r.minX << ", " << r.minY << ")-(" << r.maxX << ", " << r.maxY << ") "
        << r.pixels << " pixels, peak ref " << r.peakReferenceSpecular << " test "
        << r.peakTestSpecular << ", lost " << r.energyLost << " added " << r.energyAdded
        << ", primitives";
    for (const PrimitiveId& id : r.primitives) out << ' ' << id.object << ':' << id.primitive;
    return out << '}';
}

bool canDetect(const image::Frame& reference, const image::Frame& test) {
    if (!canClassify(reference, test)) return false;
    for (const image::Frame* frame : {&reference, &test}) {
        for (std::string_view c : image::aov::color) {
            if (!frame->hasChannel(c)) return false;
        }
        for (std::string_view c : image::aov::specular) {
            if (!frame->hasChannel(c)) return false;
        }
    }
    return true;
}

std::vector<RowStretch> eligibleStretches(std::span<const PixelClass> classes, int width, int height) {
    const auto w = static_cast<std::size_t>(width);
    if (classes.size() != w * static_cast<std::size_t>(height)) {
        throw std::invalid_argument("eligibleStretches: one pixel class per pixel expected");
    }
    // Eight classes at a time, from each end of a row: a word holds no eligible pixel when
    // every byte is coverage (2) or background (3), i.e. is 2 with its low bit cleared.
    static_assert(sizeof(PixelClass) == 1 && static_cast<int>(PixelClass::coverage) == 2 &&
                  static_cast<int>(PixelClass::background) == 3);
    constexpr std::uint64_t twos = 0x0202020202020202u, highBits = 0xFEFEFEFEFEFEFEFEu;
    const auto* bytes = reinterpret_cast<const std::uint8_t*>(classes.data());
    auto noneIn = [bytes](std::size_t i) {
        std::uint64_t word;
        std::memcpy(&word, bytes + i, sizeof word);
        return ((word ^ twos) & highBits) == 0;
    };
    auto eligible = [&classes](std::size_t i) { return DetectorInput::eligibleClass(classes[i]); };
    std::vector<RowStretch> rows(static_cast<std::size_t>(height));
    for (std::size_t y = 0; y < rows.size(); ++y) {
        const std::size_t row = y * w, rowEnd = row + w;
        std::size_t first = row;
        while (first + 8 <= rowEnd && noneIn(first)) first += 8;
        while (first < rowEnd && !eligible(first)) ++first;
        if (first == rowEnd) {
            rows[y] = {row, row};
            continue;
        }
        std::size_t last = rowEnd;  // one past the last eligible pixel; first is one
        while (last >= first + 8 && noneIn(last - 8)) last -= 8;
        while (!eligible(last - 1)) --last;
        rows[y] = {first, last};
    }
    return rows;
}

DetectorInput makeDetectorInput(const image::Frame& reference, const image::Frame& test,
                                std::span<const PixelClass> classes) {
    if (reference.width() != test.width() || reference.height() != test.height()) {
        throw std::invalid_argument("detectors: frames differ in size");
    }
    if (!canDetect(reference, test)) {
        throw std::invalid_argument(
            "detectors: both frames need R, G, B, A, objectID, primID and specular.R/G/B");
    }
    if (classes.size() != reference.pixelCount()) {
        throw std::invalid_argument("detectors: one pixel class per pixel expected");
    }
    DetectorInput input{reference,
                        test,
                        classes,
                        Luminance(reference, image::aov::specular),
                        Luminance(test, image::aov::specular),
                        Luminance(reference, image::aov::diffuse),
                        Luminance(test, image::aov::diffuse),
                        eligibleStretches(classes, reference.width(), reference.height())};
    if (input.referenceDiffuse.empty() || input.testDiffuse.empty()) {  // both or neither
        input.referenceDiffuse = {};
        input.testDiffuse = {};
    }
    return input;
}

DetectorResult regionsOf(std::span<const std::uint8_t> mask, const DetectorInput& input,
                         const DetectorOptions& options) {
    return regionsOf(mask, input, options, input.referenceSpecular, input.testSpecular);
}

DetectorResult regionsOf(std::span<const std::uint8_t> mask, const DetectorInput& input,
                         const DetectorOptions& options, const Luminance& reference, const Luminance& test) {
    const Components components =
        componentsOfSet(mask, input.eligibleRows, input.reference.width(), input.reference.height());
    const std::vector<std::uint8_t> all(static_cast<std::size_t>(components.count), 1);
    return regionsOf(components, all, mask, input, options, reference, test);
}

DetectorResult regionsOf(const Components& groups, const DetectorInput& input, const DetectorOptions& options,
                         const Luminance& reference, const Luminance& test) {
    if (groups.labels.size() != input.reference.pixelCount()) {
        throw std::invalid_argument("regionsOf: one label per pixel expected");
    }
    const std::vector<std::uint8_t> all(static_cast<std::size_t>(groups.count), 1);
    return regionsOf(groups, all, input, options, reference, test);
}

DetectorResult regionsOf(const Components& components, std::span<const std::uint8_t> kept,
                         const DetectorInput& input, const DetectorOptions& options, const Luminance& reference,
                         const Luminance& test) {
    auto everyPixel = [&components](auto visit) {
        for (std::size_t i = 0; i < components.labels.size(); ++i) {
            if (components.labels[i] >= 0) visit(i);
        }
    };
    return regionsOfLabelled(components, kept, everyPixel, input, options, reference, test);
}

DetectorResult regionsOf(const Components& components, std::span<const std::uint8_t> kept,
                         std::span<const std::uint8_t> mask, const DetectorInput& input, const DetectorOptions& options,
                         const Luminance& reference, const Luminance& test) {
    if (mask.size() != components.labels.size()) throw std::invalid_argument("regionsOf: one mask byte per pixel expected");
    // The labelled pixels are the mask's set ones (the only labels written): its bytes are
    // a quarter of the labels'.
    return regionsOfLabelled(
        components, kept, [mask, &input](auto visit) { forEachSet(mask, input.eligibleRows, visit); }, input, options,
        reference, test);
}

namespace {

template <typename ForEachLabelled>
DetectorResult regionsOfLabelled(const Components& components, std::span<const std::uint8_t> kept,
                                 ForEachLabelled forEachLabelled, const DetectorInput& input,
                                 const DetectorOptions& options, const Luminance& reference, const Luminance& test) {
    if (kept.size() != static_cast<std::size_t>(components.count)) {
        throw std::invalid_argument("regionsOf: one entry per component expected");
    }
    const int width = input.reference.width();
    IdPlanes referenceIds(input.reference);
    IdPlanes testIds(input.test);
    std::vector<Region> all(static_cast<std::size_t>(components.count));
    std::vector<bool> started(all.size(), false);
    forEachLabelled([&](std::size_t i) {
        int label = components.labels[i];
        if (!kept[static_cast<std::size_t>(label)]) return;
        Region& r = all[static_cast<std::size_t>(label)];
        int x = static_cast<int>(i % width);
        int y = static_cast<int>(i / width);
        if (!started[static_cast<std::size_t>(label)]) {
            started[static_cast<std::size_t>(label)] = true;
            r.minX = r.maxX = x;
            r.minY = r.maxY = y;
            r.peakReferenceSpecular = reference[i];
            r.peakTestSpecular = test[i];
        }
        r.minX = std::min(r.minX, x);
        r.maxX = std::max(r.maxX, x);
        r.minY = std::min(r.minY, y);
        r.maxY = std::max(r.maxY, y);
        ++r.pixels;
        double yr = reference[i];
        double yt = test[i];
        r.peakReferenceSpecular = std::max(r.peakReferenceSpecular, yr);
        r.peakTestSpecular = std::max(r.peakTestSpecular, yt);
        r.energyLost += std::max(0.0, yr - yt);
        r.energyAdded += std::max(0.0, yt - yr);
        referenceIds.addTo(r.primitives, i);
        testIds.addTo(r.primitives, i);
    });
    DetectorResult result;
    for (std::size_t label = 0; label < all.size(); ++label) {
        if (!kept[label]) continue;
        Region& r = all[label];
        if (r.pixels < options.minRegionPixels) {
            ++result.ignoredRegions;
            result.ignoredPixels += r.pixels;
            continue;
        }
        std::sort(r.primitives.begin(), r.primitives.end());
        r.primitives.erase(std::unique(r.primitives.begin(), r.primitives.end()),
                           r.primitives.end());
        result.pixels += r.pixels;
        result.energyLost += r.energyLost;
        result.energyAdded += r.energyAdded;
        result.regions.push_back(std::move(r));
    }
    return result;
}

}  // namespace

}  // namespace shadecheck::compare
