// The two highlight detectors are one rule with the frames' roles swapped.
#include "compare/highlights.h"

#include <cstdint>
#include <vector>

#include "compare/components.h"

namespace shadecheck::compare {

namespace {

// Flags the highlights of `present` (connected sets of significant pixels) over which
// `absent` carries less than the ratio of their specular energy.
DetectorResult detectAbsent(const DetectorInput& input, const DetectorOptions& options,
                            const Luminance& present, const Luminance& absent) {
    PixelBuffer<std::uint8_t> highlight(present.size(), 0);
    for (std::size_t i = 0; i < highlight.size(); ++i) {
        highlight[i] = input.eligible(i) && present[i] >= options.highlightThreshold;
    }
    Components highlights = connectedComponents(highlight, input.reference.width(), input.reference.height());
    if (highlights.count == 0) return {};  // what regionsOf finds in an empty mask
    std::vector<double> presentEnergy(static_cast<std::size_t>(highlights.count), 0.0);
    std::vector<double> absentEnergy(presentEnergy.size(), 0.0);
    for (std::size_t i = 0; i < highlight.size(); ++i) {
        if (int label = highlights.labels[i]; label >= 0) {
            presentEnergy[static_cast<std::size_t>(label)] += present[i];
            absentEnergy[static_cast<std::size_t>(label)] += absent[i];
        }
    }
    // A highlight is flagged whole, so the flagged mask's components are the flagged highlights.
    std::vector<std::uint8_t> flagged(presentEnergy.size(), 0);
    bool any = false;
    for (std::size_t l = 0; l < flagged.size(); ++l) {
        flagged[l] = absentEnergy[l] < options.highlightRatio * presentEnergy[l];
        any = any || flagged[l];
    }
    if (!any) return {};  // no region kept: regionsOf's result is empty
    return regionsOf(highlights, flagged, input, options, input.referenceSpecular, input.testSpecular);
}

}  // namespace

DetectorResult detectMissedHighlights(const DetectorInput& input, const DetectorOptions& options) {
    return detectAbsent(input, options, input.referenceSpecular, input.testSpecular);
}

DetectorResult detectSmearedHighlights(const DetectorInput& input, const DetectorOptions& options) {
    return detectAbsent(input, options, input.testSpecular, input.referenceSpecular);
}

}  // namespace shadecheck::compare
