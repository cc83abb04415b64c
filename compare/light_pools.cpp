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

// Flags the pools among `sets` (the connected sets of one object's pixels where `present`
// exceeds `absent` by the threshold; `candidate` their mask, the pixels labelled): those
// over which `absent` carries less than `ratio` of `present`'s energy and whose brightest
// pixel is the light's maximum.
void flagPools(const Components& sets, std::span<const std::uint8_t> candidate, const DetectorInput& input,
               const DetectorOptions& options, const Luminance& present, const Luminance& absent,
               std::span<const float> object, PixelBuffer<std::uint8_t>& flagged) {
    const int width = input.reference.width();
    const int height = input.reference.height();
    std::vector<double> presentEnergy(static_cast<std::size_t>(sets.count), 0.0);
    std::vector<double> absentEnergy(presentEnergy.size(), 0.0);
    std::vector<std::size_t> peak(presentEnergy.size(), 0);  // the set's brightest pixel of `present`
    std::vector<bool> seen(presentEnergy.size(), false);
    forEachSet(candidate, [&](std::size_t i) {  // the labelled pixels, in scan order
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
    forEachSet(candidate, [&](std::size_t i) {
        if (isFlagged[static_cast<std::size_t>(sets.labels[i])]) flagged[i] = 1;
    });
}

DetectorResult detectPools(const DetectorInput& input, const DetectorOptions& options,
                           const Luminance& present, const Luminance& absent) {
    if (present.empty() || absent.empty()) return {};
    const PixelBuffer<std::uint8_t> flagged = poolMask(input, options, present, absent);
    if (std::find(flagged.begin(), flagged.end(), 1) == flagged.end()) return {};  // what regionsOf finds in an empty mask
    // Energies in the frames' own roles: lost is the reference's surplus, added the test's.
    return regionsOf(flagged, input, options, input.referenceDiffuse, input.testDiffuse);
}

// Regions of a color difference, energies of the color luminance.
DetectorResult detectColorChange(const DetectorInput& input, const DetectorOptions& options, bool darker) {
    const Luminance reference(input.reference, image::aov::color);
    const Luminance test(input.test, image::aov::color);
    PixelBuffer<std::uint8_t> flagged(reference.size(), 0);
    for (std::size_t i = 0; i < flagged.size(); ++i) {
        const double change = darker ? test[i] - reference[i] : reference[i] - test[i];
        flagged[i] = input.eligible(i) && change >= options.effectThreshold;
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
        flagPools(connectedComponents(candidate, width, height), candidate, input, options, present, absent, object,
                  flagged);
    }
    return flagged;
}

PixelBuffer<std::uint8_t> poolMask(const DetectorInput& input, const DetectorOptions& options,
                                   const Luminance& present, const Luminance& absent) {
    const std::span<const float> object = input.reference.channel(image::aov::objectId);
    PixelBuffer<std::uint8_t> flagged(present.size(), 0);
    PixelBuffer<std::uint8_t> candidate(present.size(), 0);
    std::uint8_t any = 0;
    {
        // Locals and bitwise operators, as in highlights.cpp: a loop the compiler vectorizes.
        const PixelClass* classes = input.classes.data();
        const float* id = object.data();
        const float *pr = present.r.data(), *pg = present.g.data(), *pb = present.b.data();
        const float *ar = absent.r.data(), *ag = absent.g.data(), *ab = absent.b.data();
        const double threshold = options.poolThreshold;
        std::uint8_t* out = candidate.data();
        for (std::size_t i = 0; i < candidate.size(); ++i) {
            // id[i] == id[i]: a NaN id is no object (the plain path's "== id" never holds).
            const double lift = specularLuminance(pr[i], pg[i], pb[i]) - specularLuminance(ar[i], ag[i], ab[i]);
            const bool set = DetectorInput::eligibleClass(classes[i]) & (id[i] == id[i]) & (lift >= threshold);
            out[i] = set;
            any |= set;
        }
    }
    if (!any) return flagged;  // no set, no pool
    const Components sets = componentsOfSet(candidate, object, input.reference.width(), input.reference.height());
    flagPools(sets, candidate, input, options, present, absent, object, flagged);
    return flagged;
}

DetectorResult detectMissedLightPools(const DetectorInput& input, const DetectorOptions& options) {
    return detectPools(input, options, input.referenceDiffuse, input.testDiffuse);
}

DetectorResult detectSmearedLightPools(const DetectorInput& input, const DetectorOptions& options) {
    return detectPools(input, options, input.testDiffuse, input.referenceDiffuse);
}

DetectorResult detectShadows(const DetectorInput& input, const DetectorOptions& options) {
    return detectColorChange(input, options, true);
}

DetectorResult detectReflections(const DetectorInput& input, const DetectorOptions& options) {
    return detectColorChange(input, options, false);
}

}  // namespace shadecheck::compare
