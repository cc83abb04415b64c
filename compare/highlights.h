// Missed and smeared highlights: the specular term present in one frame and not the other.
#pragma once

#include "compare/detector.h"

namespace shadecheck::compare {

// missed_highlight: a highlight of the reference that the test does not show. A
// highlight is a connected set (8-connected, eligible pixels, detector.h) where the
// reference's specular is significant, Yr >= highlightThreshold; it is missed when the
// test shows less than highlightRatio of its specular energy there,
//     sum Yt < highlightRatio * sum Yr   over the highlight's pixels.
// The signature of Gouraud shading interpolating vertex colors that all sit outside a
// tight lobe whose peak falls inside a triangle. The rule is per highlight, not per
// pixel, so that a highlight the test draws slightly smaller or shifted (Phong on a
// coarse mesh against the true sphere) is not "missed" on the ring where it differs.
// The region reported is the whole highlight.
DetectorResult detectMissedHighlights(const DetectorInput& input, const DetectorOptions& options);

// smeared_highlight: the converse with the roles swapped, a highlight of the test
// (Yt >= highlightThreshold) over which the reference has less than highlightRatio of
// the test's specular energy: Gouraud spreading one vertex's highlight over the large
// triangles around it.
DetectorResult detectSmearedHighlights(const DetectorInput& input, const DetectorOptions& options);

}  // namespace shadecheck::compare
