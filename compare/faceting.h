// Faceting: color jumps across the test's primitive boundaries that the reference lacks.
#pragma once

#include <cstdint>
#include <vector>

#include "compare/detector.h"
#include "compare/pixel_buffer.h"

namespace shadecheck::compare {

// For each pair of horizontally or vertically adjacent pixels p, q (4-neighbours; a
// diagonal boundary is a staircase of such pairs) that are both eligible (detector.h),
// lie on the same object in the test and on different primitives there
// (test objectID equal, test primID different), with
//     step_test = max over R, G, B of |T(p) - T(q)|
//     step_ref  = max over R, G, B of |R(p) - R(q)|,
// both p and q are flagged when step_test - step_ref > facetStep and also
// step_test - slope > facetStep, where slope is the larger of the test's steps from p
// to the pixel before it and from q to the pixel after it (p - (q - p), q + (q - p)),
// which must both be eligible and on the same object: a pair one pixel from the
// object's silhouette is not judged (a ramp steepens towards a silhouette, and the one
// remaining step understates it; flat facets that close to it go too). Flat shading
// jumps at every triangle edge and is constant inside; Gouraud and Phong are
// continuous there (Gouraud's Mach bands are a jump in slope, not in value, and a
// steep ramp, Gouraud over a large triangle or any mode over triangles seen edge-on at
// the silhouette, steps as much beside the edge as across it: the slope term keeps it
// out; facets of triangles under 2 pixels across go with it), and a real edge in the reference (a
// shadow, a texture) cancels out in the subtraction. Only the test's primitives
// matter: the reference may be an exact surface with no triangles at all. The flagged
// pixels of one test object make one region, the object's faceted surface (its facets
// are one finding, not dozens), whether or not they touch.
DetectorResult detectFaceting(const DetectorInput& input, const DetectorOptions& options);

// The flagged pixels above (1), row-major. plain: every pair judged in full, the
// reference the tests hold the default (pairs off primitive boundaries skipped) to.
PixelBuffer<std::uint8_t> facetMask(const DetectorInput& input, const DetectorOptions& options, bool plain = false);

}  // namespace shadecheck::compare
