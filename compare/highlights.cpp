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
    {
        // Locals, not the inputs' members: a byte store may alias those, which would keep
        // the loop from vectorizing. Bitwise & and |: no branch per pixel.
        const PixelClass* classes = input.classes.data();
        const float* r = present.r.data();
        const float* g = present.g.data();
        const float* b = present.b.data();
        const double threshold = options.highlightThreshold;
        std::uint8_t* out = highlight.data();
        std::uint8_t any = 0;
        for (const RowStretch& row : input.eligibleRows) {  // the mask stays 0 outside
            const std::size_t end = row.end;
            for (std::size_t i = row.begin; i < end; ++i) {
                const bool set =
                    DetectorInput::eligibleClass(classes[i]) & (specularLuminance(r[i], g[i], b[i]) >= threshold);
                out[i] = set;
                any |= set;
            }
        }
        if (!any) return {};  // what regionsOf finds in an empty mask
    }
    Components highlights =
        componentsOfSet(highlight, input.eligibleRows, input.reference.width(), input.reference.height());
    std::vector<double> presentEnergy(static_cast<std::size_t>(highlights.count), 0.0);
    std::vector<double> absentEnergy(presentEnergy.size(), 0.0);
    forEachSet(highlight, input.eligibleRows, [&](std::size_t i) {  // the labelled pixels, in scan order
        const auto label = static_cast<std::size_t>(highlights.labels[i]);
        presentEnergy[label] += present[i];
        absentEnergy[label] += absent[i];
    });
    // A highlight is flagged whole, so the flagged mask's components are the flagged highlights.
    std::vector<std::uint8_t> flagged(presentEnergy.size(), 0);
    bool any = false;
    for (std::size_t l = 0; l < flagged.size(); ++l) {
        flagged[l] = absentEnergy[l] < options.highlightRatio * presentEnergy[l];
        any = any || flagged[l];
    }
    if (!any) return {};  // no region kept: regionsOf's result is empty
    return regionsOf(highlights, flagged, highlight, input, options, input.referenceSpecular, input.testSpecular);
}

}  // namespace

DetectorResult detectMissedHighlights(const DetectorInput& input, const DetectorOptions& options) {
    return detectAbsent(input, options, input.referenceSpecular, input.testSpecular);
}

DetectorResult detectSmearedHighlights(const DetectorInput& input, const DetectorOptions& options) {
    return detectAbsent(input, options, input.testSpecular, input.referenceSpecular);
}

}  // namespace shadecheck::compare
