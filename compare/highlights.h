// Missed and smeared highlights: the specular term present in one frame and not the other.
#pragma once

#include "compare/detector.h"

namespace shadecheck::compare {

// missed_highlight: eligible pixels (detector.h) where the reference's specular is
// significant and the test shows less than highlightRatio of it,
//     Yr >= highlightThreshold  and  Yt < highlightRatio * Yr,
// the signature of Gouraud shading interpolating vertex colors that all sit outside a
// tight lobe whose peak falls inside a triangle.
DetectorResult detectMissedHighlights(const DetectorInput& input, const DetectorOptions& options);

// smeared_highlight: the converse, test specular without reference specular,
//     Yt >= highlightThreshold  and  Yr < highlightRatio * Yt,
// Gouraud spreading one vertex's highlight over the triangles around it.
DetectorResult detectSmearedHighlights(const DetectorInput& input, const DetectorOptions& options);

}  // namespace shadecheck::compare
