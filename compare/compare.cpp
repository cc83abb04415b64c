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
#include "compare/tasks.h"
#include "image/aov.h"

namespace shadecheck::compare {

namespace {

bool hasLayer(const image::Frame& frame, const std::array<std::string_view, 3>& channels) {
    for (std::string_view c : channels) {
        if (!frame.hasChannel(c)) return false;
    }
    return true;
}

// The statistics of an explained comparison: every pixel, each class, and the interior
// on each shading term (no per-pixel memory). On the calling thread alone.
void measureStatistics(const image::Frame& reference, const image::Frame& test, const ChannelPlanes& planes,
                       const Thresholds& thresholds, const std::vector<PixelClass>& classes, Result& result) {
    constexpr unsigned oneThread = 1;
    OverallAndClasses measured = measureOverallAndByClass(planes, thresholds, classes, oneThread);
    result.overall = std::move(measured.overall);
    ClassBreakdown& b = *result.classes;
    b.interior = std::move(measured.byClass[static_cast<std::size_t>(PixelClass::interior)]);
    b.edge = std::move(measured.byClass[static_cast<std::size_t>(PixelClass::edge)]);
    b.coverage = std::move(measured.byClass[static_cast<std::size_t>(PixelClass::coverage)]);
    b.background = std::move(measured.byClass[static_cast<std::size_t>(PixelClass::background)]);
    b.seam = std::move(measured.byClass[static_cast<std::size_t>(PixelClass::seam)]);
    const std::array<std::pair<std::string_view, std::array<std::string_view, 3>>, 3> terms = {{
        {"ambient", image::aov::ambient},
        {"diffuse", image::aov::diffuse},
        {"specular", image::aov::specular},
    }};
    for (const auto& [name, channels] : terms) {
        if (!hasLayer(reference, channels) || !hasLayer(test, channels)) continue;
        std::vector<std::string> names(channels.begin(), channels.end());
        ChannelPlanes termPlanes = planesOf(reference, test, names);
        b.interiorTerms.emplace(name, measureClass(termPlanes, thresholds, classes, PixelClass::interior, oneThread));
    }
}

// What needs the pixels' neighbourhoods: the error beyond the slope, and the detectors.
// On the calling thread alone, one after the other, so that the per-pixel memory at its
// peak is one detector's (workingBytesPerPixel).
void explainRegions(const image::Frame& reference, const image::Frame& test, const ChannelPlanes& planes,
                    const CompareOptions& options, Result& result) {
    const std::vector<PixelClass>& classes = result.pixelClasses;
    ClassBreakdown& b = *result.classes;
    b.specularRelativeError = options.specularRelativeError;
    const SpecularAllowance allowance(reference, options.specularRelativeError);
    b.interiorExcess = largestExcess(planes, classes, PixelClass::interior, {}, allowance);
    {
        const std::vector<std::uint8_t> continuous = continuousSeams(reference, test, classes);
        b.seamExcess =
            continuous.empty() ? std::nullopt : largestExcess(planes, classes, PixelClass::seam, continuous, allowance);
    }
    if (!canDetect(reference, test)) return;
    DetectorInput input = makeDetectorInput(reference, test, classes);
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
    if (options.explain && canClassify(reference, test)) {
        result.surfaces = options.surfaces.value_or(surfaceMatchOf(reference, test));
        const unsigned threads = threadsFor(reference.pixelCount(), options.threads);
        result.pixelClasses = classifyPixels(reference, test, *result.surfaces, threads);
        result.classes.emplace();
        // Two lanes that share nothing but the inputs, each deterministic on its own
        // thread: the statistics, and the neighbourhood work (about as long at 640x480).
        runTasks(2, threads, [&](std::size_t lane) {
            if (lane == 0) measureStatistics(reference, test, planes, options.thresholds, result.pixelClasses, result);
            else explainRegions(reference, test, planes, options, result);
        });
    } else {
        result.overall = measure(planes, options.thresholds, options.threads);
    }

    Decision decision = decide(result.overall, options.thresholds);
    result.verdict = decision.verdict;
    result.reasons = std::move(decision.reasons);
    return result;
}

}  // namespace shadecheck::compare
