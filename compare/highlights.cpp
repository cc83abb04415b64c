// The two highlight detectors are one rule with the frames' roles swapped.
#include "compare/highlights.h"

#include <cstdint>
#include <vector>

namespace shadecheck::compare {

namespace {

// Flags pixels where `present` is significant and `absent` shows less than the ratio.
DetectorResult detectAbsent(const DetectorInput& input, const DetectorOptions& options,
                            const std::vector<double>& present, const std::vector<double>& absent) {
    std::vector<std::uint8_t> mask(present.size(), 0);
    for (std::size_t i = 0; i < mask.size(); ++i) {
        mask[i] = input.eligible(i) && present[i] >= options.highlightThreshold &&
                  absent[i] < options.highlightRatio * present[i];
    }
    return regionsOf(mask, input, options);
}

}  // namespace

DetectorResult detectMissedHighlights(const DetectorInput& input, const DetectorOptions& options) {
    return detectAbsent(input, options, input.referenceSpecular, input.testSpecular);
}

DetectorResult detectSmearedHighlights(const DetectorInput& input, const DetectorOptions& options) {
    return detectAbsent(input, options, input.testSpecular, input.referenceSpecular);
}

}  // namespace shadecheck::compare
