// The comparison pipeline: channels, statistics, classes, detectors, verdict.
#include "compare/compare.h"

#include <array>
#include <cmath>
#include <stdexcept>
#include <string_view>

#include "compare/channel_selection.h"
#include "compare/faceting.h"
#include "compare/gradient_excess.h"
#include "compare/light_pools.h"
#include "compare/highlights.h"
#include "compare/not_comparable.h"
#include "image/aov.h"

namespace shadecheck::compare {

namespace {

bool hasLayer(const image::Frame& frame, const std::array<std::string_view, 3>& channels) {
    for (std::string_view c : channels) {
        if (!frame.hasChannel(c)) return false;
    }
    return true;
}

ClassBreakdown measureClasses(const image::Frame& reference, const image::Frame& test,
                              const ChannelPlanes& planes, const Thresholds& thresholds,
                              const std::vector<PixelClass>& classes, unsigned threads,
                              double specularRelativeError) {
    std::array<ErrorStats, pixelClassCount> byClass = measureByClass(planes, thresholds, classes, threads);
    ClassBreakdown b;
    b.interior = byClass[static_cast<std::size_t>(PixelClass::interior)];
    b.edge = byClass[static_cast<std::size_t>(PixelClass::edge)];
    b.coverage = byClass[static_cast<std::size_t>(PixelClass::coverage)];
    b.background = byClass[static_cast<std::size_t>(PixelClass::background)];
    b.seam = byClass[static_cast<std::size_t>(PixelClass::seam)];
    b.specularRelativeError = specularRelativeError;
    const SpecularAllowance allowance(reference, specularRelativeError);
    b.interiorExcess = largestExcess(planes, classes, PixelClass::interior, {}, allowance);
    const std::vector<std::uint8_t> continuous = continuousSeams(reference, test, classes);
    b.seamExcess =
        continuous.empty() ? std::nullopt : largestExcess(planes, classes, PixelClass::seam, continuous, allowance);
    const std::array<std::pair<std::string_view, std::array<std::string_view, 3>>, 3> terms = {{
        {"ambient", image::aov::ambient},
        {"diffuse", image::aov::diffuse},
        {"specular", image::aov::specular},
    }};
    for (const auto& [name, channels] : terms) {
        if (!hasLayer(reference, channels) || !hasLayer(test, channels)) continue;
        std::vector<std::string> names(channels.begin(), channels.end());
        ChannelPlanes termPlanes = planesOf(reference, test, names);
        b.interiorTerms.emplace(name, measureClass(termPlanes, thresholds, classes, PixelClass::interior, threads));
    }
    return b;
}

}  // namespace

Result compare(const image::Frame& reference, const image::Frame& test,
               const CompareOptions& options) {
    validate(options.thresholds);
    validate(options.detectors);
    if (!(options.specularRelativeError >= 0.0) || !std::isfinite(options.specularRelativeError)) {
        throw std::invalid_argument("specularRelativeError must be finite and >= 0");
    }
    if (reference.width() != test.width() || reference.height() != test.height()) {
        throw NotComparableError::sizes(reference.width(), reference.height(), test.width(),
                                        test.height());
    }
    ChannelSelection selection = selectChannels(reference, test, options.channels);

    Result result;
    result.width = reference.width();
    result.height = reference.height();
    result.channels = selection.compared;
    result.onlyInReference = selection.onlyInReference;
    result.onlyInTest = selection.onlyInTest;
    result.thresholds = options.thresholds;
    result.detectorOptions = options.detectors;

    ChannelPlanes planes = planesOf(reference, test, result.channels);
    result.overall = measure(planes, options.thresholds, options.threads);

    if (options.explain && canClassify(reference, test)) {
        result.surfaces = options.surfaces.value_or(surfaceMatchOf(reference, test));
        result.pixelClasses = classifyPixels(reference, test, *result.surfaces);
        result.classes =
            measureClasses(reference, test, planes, options.thresholds, result.pixelClasses, options.threads,
                           options.specularRelativeError);
        if (canDetect(reference, test)) {
            DetectorInput input = makeDetectorInput(reference, test, result.pixelClasses);
            if (options.detect == DetectorSet::effects) {
                result.effectChanges = EffectChanges{detectShadows(input, options.detectors),
                                                     detectReflections(input, options.detectors)};
            } else {
                result.artifacts = Artifacts{detectMissedHighlights(input, options.detectors),
                                             detectSmearedHighlights(input, options.detectors),
                                             detectFaceting(input, options.detectors),
                                             detectMissedLightPools(input, options.detectors),
                                             detectSmearedLightPools(input, options.detectors)};
            }
        }
    }

    Decision decision = decide(result.overall, options.thresholds);
    result.verdict = decision.verdict;
    result.reasons = std::move(decision.reasons);
    return result;
}

}  // namespace shadecheck::compare
