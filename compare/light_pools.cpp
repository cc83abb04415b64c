// The light pool detectors are the highlight rule on the diffuse term (highlights.h),
// flagged by the difference rather than by the term alone: diffuse light is everywhere
// a surface is lit, a pool is where the two frames part.
#include "compare/light_pools.h"

#include <algorithm>
#include <cstdint>
#include <set>
#include <span>
#include <vector>

#include "compare/components.h"
#include "image/aov.h"

namespace shadecheck::compare {

namespace {

// Keeps set in `candidate` (the mask of `sets`, the connected sets of one object's pixels
// where `present` exceeds `absent` by the threshold, the pixels labelled, all within
// `rows`) only the pools: the sets over which `absent` carries less than `ratio` of
// `present`'s energy and whose brightest pixel is the light's maximum.
void keepPools(const Components& sets, PixelBuffer<std::uint8_t>& candidate, std::span<const RowStretch> rows,
               const DetectorInput& input, const DetectorOptions& options, const Luminance& present,
               const Luminance& absent, std::span<const float> object) {
    const int width = input.reference.width();
    const int height = input.reference.height();
    std::vector<double> presentEnergy(static_cast<std::size_t>(sets.count), 0.0);
    std::vector<double> absentEnergy(presentEnergy.size(), 0.0);
    std::vector<std::size_t> peak(presentEnergy.size(), 0);  // the set's brightest pixel of `present`
    std::vector<bool> seen(presentEnergy.size(), false);
    forEachSet(candidate, rows, [&](std::size_t i) {  // the labelled pixels, in scan order
        const auto l = static_cast<std::size_t>(sets.labels[i]);
        presentEnergy[l] += present[i];
        absentEnergy[l] += absent[i];
        if (!seen[l] || present[i] > present[peak[l]]) peak[l] = i;
        seen[l] = true;
    });
    // A pool holds its light's maximum: no neighbour of its brightest pixel on the same
    // object is brighter (a darker one outside the set may be across a crease, say the
    // floor slab's front face). A ramp that one frame merely shades lower (a coarse
    // sphere's side under a directional light) peaks where the ramp goes on rising.
    auto isPool = [&](std::size_t l) {
        const std::size_t p = peak[l];
        const float id = object[p];  // the set's object
        const int x = static_cast<int>(p % width), y = static_cast<int>(p / width);
        for (int dy = -1; dy <= 1; ++dy) {
            for (int dx = -1; dx <= 1; ++dx) {
                const int nx = x + dx, ny = y + dy;
                if (nx < 0 || ny < 0 || nx >= width || ny >= height) continue;
                const std::size_t j = static_cast<std::size_t>(ny) * width + nx;
                if (!input.eligible(j) || object[j] != id) continue;  // another object in front: an occlusion, not the border
                if (present[j] > present[p]) return false;
            }
        }
        return true;
    };
    std::vector<std::uint8_t> isFlagged(presentEnergy.size(), 0);
    for (std::size_t l = 0; l < isFlagged.size(); ++l) {
        isFlagged[l] = absentEnergy[l] < options.highlightRatio * presentEnergy[l] && isPool(l);
    }
    forEachSet(candidate, rows,
               [&](std::size_t i) { candidate[i] = isFlagged[static_cast<std::size_t>(sets.labels[i])]; });
}

// The pools among a mask's candidates (poolMasks), kept in the mask itself.
void keepPoolsOf(PixelBuffer<std::uint8_t>& candidate, bool any, const DetectorInput& input,
                 const DetectorOptions& options, const Luminance& present, const Luminance& absent) {
    if (!any) return;  // no set, no pool
    const std::span<const float> object = input.reference.channel(image::aov::objectId);
    const Components sets =
        componentsOfSet(candidate, object, input.eligibleRows, input.reference.width(), input.reference.height());
    keepPools(sets, candidate, input.eligibleRows, input, options, present, absent, object);
}

// The regions of a mask of pools, energies in the frames' own roles: lost is the
// reference's surplus, added the test's.
DetectorResult poolRegions(const PixelBuffer<std::uint8_t>& flagged, const DetectorInput& input,
                           const DetectorOptions& options) {
    if (!anySet(flagged, input.eligibleRows)) return {};  // what regionsOf finds in an empty mask
    return regionsOf(flagged, input, options, input.referenceDiffuse, input.testDiffuse);
}

// Regions of a color difference, energies of the color luminance.
DetectorResult detectColorChange(const DetectorInput& input, const DetectorOptions& options, bool darker) {
    const Luminance reference(input.reference, image::aov::color);
    const Luminance test(input.test, image::aov::color);
    PixelBuffer<std::uint8_t> flagged(reference.size(), 0);
    for (const RowStretch& row : input.eligibleRows) {
        for (std::size_t i = row.begin; i < row.end; ++i) {
            const double change = darker ? test[i] - reference[i] : reference[i] - test[i];
            flagged[i] = input.eligible(i) && change >= options.effectThreshold;
        }
    }
    return regionsOf(flagged, input, options, reference, test);
}

}  // namespace

PixelBuffer<std::uint8_t> poolMaskPlain(const DetectorInput& input, const DetectorOptions& options,
                                        const Luminance& present, const Luminance& absent) {
    const int width = input.reference.width();
    const int height = input.reference.height();
    const std::span<const float> object = input.reference.channel(image::aov::objectId);
    PixelBuffer<std::uint8_t> flagged(present.size(), 0);
    const std::vector<RowStretch> everyRow = wholeRows(width, height);
    // One object at a time: a pool on the floor and a brighter patch on the teapot beside
    // it are two sets, each with its own maximum.
    std::set<float> objects;
    for (std::size_t i = 0; i < present.size(); ++i) {
        if (input.eligible(i)) objects.insert(object[i]);
    }
    for (float id : objects) {
        PixelBuffer<std::uint8_t> candidate(present.size(), 0);
        for (std::size_t i = 0; i < candidate.size(); ++i) {
            candidate[i] = input.eligible(i) && object[i] == id && present[i] - absent[i] >= options.poolThreshold;
        }
        keepPools(connectedComponents(candidate, width, height), candidate, everyRow, input, options, present, absent,
                  object);
        for (std::size_t i = 0; i < candidate.size(); ++i) flagged[i] |= candidate[i];
    }
    return flagged;
}

PoolMasks poolMasks(const DetectorInput& input, const DetectorOptions& options) {
    const Luminance& reference = input.referenceDiffuse;
    const Luminance& test = input.testDiffuse;
    // 0 outside the eligible stretches, where the loops below write every byte.
    PoolMasks masks{PixelBuffer<std::uint8_t>(reference.size(), 0), PixelBuffer<std::uint8_t>(reference.size(), 0)};
    std::uint8_t any = 0;  // bit 0: a missed candidate, bit 1: a smeared one
    {
        // Locals and bitwise operators, as in highlights.cpp: loops the compiler vectorizes
        // (with one store a pixel; a second loop parts the two bits). Both masks from one
        // lift Yr - Yt: the smeared one's Yt - Yr is its exact negation.
        const PixelClass* classes = input.classes.data();
        const float* id = input.reference.channel(image::aov::objectId).data();
        const float *rr = reference.r.data(), *rg = reference.g.data(), *rb = reference.b.data();
        const float *tr = test.r.data(), *tg = test.g.data(), *tb = test.b.data();
        const double threshold = options.poolThreshold;
        std::uint8_t* missed = masks.missed.data();
        std::uint8_t* smeared = masks.smeared.data();
        for (const RowStretch& row : input.eligibleRows) {
            const std::size_t begin = row.begin, end = row.end;  // locals: the byte stores may alias them
            for (std::size_t i = begin; i < end; ++i) {
                // id[i] == id[i]: a NaN id is no object (the plain path's "== id" never holds).
                const double lift = specularLuminance(rr[i], rg[i], rb[i]) - specularLuminance(tr[i], tg[i], tb[i]);
                const bool candidate = DetectorInput::eligibleClass(classes[i]) & (id[i] == id[i]);
                const bool isMissed = candidate & (lift >= threshold);
                const bool isSmeared = candidate & (-lift >= threshold);
                const auto both = static_cast<std::uint8_t>(isMissed | (isSmeared << 1));
                missed[i] = both;
                any |= both;
            }
            for (std::size_t i = begin; i < end; ++i) {
                smeared[i] = missed[i] >> 1;
                missed[i] &= 1;
            }
        }
    }
    keepPoolsOf(masks.missed, (any & 1) != 0, input, options, reference, test);
    keepPoolsOf(masks.smeared, (any & 2) != 0, input, options, test, reference);
    return masks;
}

LightPools detectLightPools(const DetectorInput& input, const DetectorOptions& options) {
    if (input.referenceDiffuse.empty() || input.testDiffuse.empty()) return {};
    const PoolMasks masks = poolMasks(input, options);
    return {poolRegions(masks.missed, input, options), poolRegions(masks.smeared, input, options)};
}

DetectorResult detectMissedLightPools(const DetectorInput& input, const DetectorOptions& options) {
    return detectLightPools(input, options).missed;
}

DetectorResult detectSmearedLightPools(const DetectorInput& input, const DetectorOptions& options) {
    return detectLightPools(input, options).smeared;
}

DetectorResult detectShadows(const DetectorInput& input, const DetectorOptions& options) {
    return detectColorChange(input, options, true);
}

DetectorResult detectReflections(const DetectorInput& input, const DetectorOptions& options) {
    return detectColorChange(input, options, false);
}

}  // namespace shadecheck::compare
