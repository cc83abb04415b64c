// The light pool detectors are the highlight rule on the diffuse term (highlights.h),
// flagged by the difference rather than by the term alone: diffuse light is everywhere
// a surface is lit, a pool is where the two frames part.
#include "compare/light_pools.h"

#include <cstdint>
#include <optional>
#include <set>
#include <span>
#include <vector>

#include "compare/components.h"
#include "image/aov.h"

namespace shadecheck::compare {

namespace {

// The connected sets where `present` exceeds `absent` by the threshold, flagged when
// `absent` carries less than `ratio` of `present`'s energy over the set.
DetectorResult detectPools(const DetectorInput& input, const DetectorOptions& options,
                           const Luminance& present, const Luminance& absent) {
    if (present.empty() || absent.empty()) return {};
    const int width = input.reference.width();
    const int height = input.reference.height();
    const std::span<const float> object = input.reference.channel(image::aov::objectId);
    PixelBuffer<std::uint8_t> flagged(present.size(), 0);
    // One object at a time: a pool on the floor and a brighter patch on the teapot beside
    // it are two sets, each with its own maximum.
    std::set<float> objects;
    std::optional<float> last;  // neighbours mostly show one object: a set insertion per pixel cost more than the rest
    for (std::size_t i = 0; i < present.size(); ++i) {
        if (input.eligible(i) && (!last || object[i] != *last)) {
            objects.insert(object[i]);
            last = object[i];
        }
    }
    for (float id : objects) {
        auto onObject = [&](std::size_t i) { return input.eligible(i) && object[i] == id; };
        PixelBuffer<std::uint8_t> candidate(present.size(), 0);
        for (std::size_t i = 0; i < candidate.size(); ++i) {
            candidate[i] = onObject(i) && present[i] - absent[i] >= options.poolThreshold;
        }
        Components sets = connectedComponents(candidate, width, height);
        std::vector<double> presentEnergy(static_cast<std::size_t>(sets.count), 0.0);
        std::vector<double> absentEnergy(presentEnergy.size(), 0.0);
        std::vector<std::size_t> peak(presentEnergy.size(), 0);  // the set's brightest pixel of `present`
        std::vector<bool> seen(presentEnergy.size(), false);
        for (std::size_t i = 0; i < candidate.size(); ++i) {
            if (int label = sets.labels[i]; label >= 0) {
                const auto l = static_cast<std::size_t>(label);
                presentEnergy[l] += present[i];
                absentEnergy[l] += absent[i];
                if (!seen[l] || present[i] > present[peak[l]]) peak[l] = i;
                seen[l] = true;
            }
        }
        // A pool holds its light's maximum: no neighbour of its brightest pixel on the same
        // object is brighter (a darker one outside the set may be across a crease, say the
        // floor slab's front face). A ramp that one frame merely shades lower (a coarse
        // sphere's side under a directional light) peaks where the ramp goes on rising.
        auto isPool = [&](std::size_t l) {
            const std::size_t p = peak[l];
            const int x = static_cast<int>(p % width), y = static_cast<int>(p / width);
            for (int dy = -1; dy <= 1; ++dy) {
                for (int dx = -1; dx <= 1; ++dx) {
                    const int nx = x + dx, ny = y + dy;
                    if (nx < 0 || ny < 0 || nx >= width || ny >= height) continue;
                    const std::size_t j = static_cast<std::size_t>(ny) * width + nx;
                    if (!onObject(j)) continue;  // another object in front: an occlusion, not the border
                    if (present[j] > present[p]) return false;
                }
            }
            return true;
        };
        for (std::size_t i = 0; i < flagged.size(); ++i) {
            if (int label = sets.labels[i]; label >= 0) {
                const auto l = static_cast<std::size_t>(label);
                if (absentEnergy[l] < options.highlightRatio * presentEnergy[l] && isPool(l)) flagged[i] = 1;
            }
        }
    }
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
