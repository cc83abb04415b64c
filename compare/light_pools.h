// Missed and smeared light pools: the diffuse term's local maximum present in one frame
// and not the other.
#pragma once

#include <cstdint>

#include "compare/detector.h"
#include "compare/pixel_buffer.h"

namespace shadecheck::compare {

// missed_light_pool: where a point or spot light's falloff or cone puts a bright pool
// of diffuse light between far-apart vertices (a floor quad with corner vertices only,
// a Cornell box wall), Gouraud shades the vertices, all outside the pool, and
// interpolates darkness across it. A pool is a connected set of eligible pixels
// (detector.h) where the reference's diffuse luminance exceeds the test's by at least
// poolThreshold and that holds the reference's local maximum (no pixel of the same
// object next to its brightest one is brighter: the light's pool, not a ramp one frame
// shades lower); it is missed when the test shows less than highlightRatio of the
// reference's diffuse energy over it,
//     sum Dt < highlightRatio * sum Dr   over the pool's pixels.
// Region energies and peaks are of the diffuse luminance. Needs diffuse.R/G/B in both
// frames; without them no region is reported.
DetectorResult detectMissedLightPools(const DetectorInput& input, const DetectorOptions& options);

// smeared_light_pool: the converse, a pool of the test over which the reference has
// less than highlightRatio of the test's diffuse energy (one vertex near the light
// spreading its brightness over the large triangles around it).
DetectorResult detectSmearedLightPools(const DetectorInput& input, const DetectorOptions& options);

// Both detectors at once, their candidates found in one pass over the diffuse planes
// (compare() runs both; each of the two above runs this and keeps its half).
struct LightPools {
    DetectorResult missed;
    DetectorResult smeared;
};
LightPools detectLightPools(const DetectorInput& input, const DetectorOptions& options);

// The pixels of the pools that detectMissedLightPools and detectSmearedLightPools flag,
// both from one pass over the planes: every object's sets labelled at once, neighbours
// connecting only on the same object. input must carry the diffuse layers.
struct PoolMasks {
    PixelBuffer<std::uint8_t> missed;
    PixelBuffer<std::uint8_t> smeared;
};
PoolMasks poolMasks(const DetectorInput& input, const DetectorOptions& options);
// One of them found object by object, each with a mask and a labelling of its own (present
// = the reference's diffuse luminance and absent = the test's for the missed pools, the
// converse for the smeared ones): the plain path the tests hold poolMasks to, bit for bit.
PixelBuffer<std::uint8_t> poolMaskPlain(const DetectorInput& input, const DetectorOptions& options,
                                        const Luminance& present, const Luminance& absent);

// What traced effects change, for the comparison of trace exact with every effect
// (reference) against trace exact without (test): connected regions where the color's
// luminance differs by at least effectThreshold. Darker with the effects is a shadow
// (a light the surface does not see), brighter is a reflection (the mirror term adds
// specular times the radiance along the mirror direction). Energies are of the color.
DetectorResult detectShadows(const DetectorInput& input, const DetectorOptions& options);
DetectorResult detectReflections(const DetectorInput& input, const DetectorOptions& options);

}  // namespace shadecheck::compare
