// The comparison pipeline: channels, statistics, classes, detectors, verdict.
#include "compare/compare.h"

#include <array>
#include <cmath>
#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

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

// The statistics of an explained comparison over every pixel and each class (a uint16
// per pixel, the histogram counters of error_stats.h), on the calling thread alone.
void measureClasses(const ChannelPlanes& planes, const Thresholds& thresholds, const PixelClasses& classes,
                    Result& result) {
    constexpr unsigned oneThread = 1;
    OverallAndClasses measured = measureOverallAndByClass(planes, thresholds, classes, oneThread);
    result.overall = std::move(measured.overall);
    ClassBreakdown& b = *result.classes;
    b.interior = std::move(measured.byClass[static_cast<std::size_t>(PixelClass::interior)]);
    b.edge = std::move(measured.byClass[static_cast<std::size_t>(PixelClass::edge)]);
    b.coverage = std::move(measured.byClass[static_cast<std::size_t>(PixelClass::coverage)]);
    b.background = std::move(measured.byClass[static_cast<std::size_t>(PixelClass::background)]);
    b.seam = std::move(measured.byClass[static_cast<std::size_t>(PixelClass::seam)]);
}

// The interior measured on each shading layer's R, G, B ("ambient", "diffuse",
// "specular"), nullopt where a frame lacks the layer; each on the calling thread alone.
constexpr std::array<std::pair<std::string_view, std::array<std::string_view, 3>>, 3> shadingTerms = {{
    {"ambient", image::aov::ambient},
    {"diffuse", image::aov::diffuse},
    {"specular", image::aov::specular},
}};

std::optional<ErrorStats> measureTerm(const image::Frame& reference, const image::Frame& test,
                                      const std::array<std::string_view, 3>& channels, const Thresholds& thresholds,
                                      const PixelClasses& classes) {
    if (!hasLayer(reference, channels) || !hasLayer(test, channels)) return std::nullopt;
    std::vector<std::string> names(channels.begin(), channels.end());
    constexpr unsigned oneThread = 1;
    return measureClass(planesOf(reference, test, names), thresholds, classes, PixelClass::interior, oneThread);
}

// The error beyond the slope of the interior and of the continuous seams (whose mask, one
// byte per pixel, is all the memory it needs).
void measureExcess(const image::Frame& reference, const image::Frame& test, const ChannelPlanes& planes,
                   const CompareOptions& options, Result& result) {
    const PixelClasses& classes = result.pixelClasses;
    ClassBreakdown& b = *result.classes;
    const SpecularAllowance allowance(reference, options.specularRelativeError);
    b.interiorExcess = largestExcess(planes, classes, PixelClass::interior, {}, allowance);
    const PixelBuffer<std::uint8_t> continuous = continuousSeams(reference, test, classes);
    b.seamExcess =
        continuous.empty() ? std::nullopt : largestExcess(planes, classes, PixelClass::seam, continuous, allowance);
}

// The detectors, on the calling thread alone, one after the other, so that the per-pixel
// memory at its peak is one detector's (workingBytesPerPixel).
void detectRegions(const image::Frame& reference, const image::Frame& test, const CompareOptions& options,
                   Result& result) {
    const PixelClasses& classes = result.pixelClasses;
    if (!canDetect(reference, test)) return;
    DetectorInput input = makeDetectorInput(reference, test, classes);
    if (options.detect == DetectorSet::effects) {
        result.effectChanges = EffectChanges{detectShadows(input, options.detectors),
                                             detectReflections(input, options.detectors)};
    } else {
        LightPools pools = detectLightPools(input, options.detectors);
        result.artifacts = Artifacts{detectMissedHighlights(input, options.detectors),
                                     detectSmearedHighlights(input, options.detectors),
                                     detectFaceting(input, options.detectors), std::move(pools.missed),
                                     std::move(pools.smeared)};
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
        result.classes->specularRelativeError = options.specularRelativeError;
        // Tasks that share nothing but the inputs, each deterministic on its own thread
        // and writing only its own part of the Result, taken in this order by whichever
        // thread is free: the two longest first, the detectors (one task, so that their
        // memory is never needed twice at once) and the statistics of every pixel and
        // class, then the excess (its seam mask the only memory beside the detectors')
        // and the terms' statistics, which even out the two threads' time.
        std::array<std::optional<ErrorStats>, shadingTerms.size()> terms;
        runTasks(3 + terms.size(), threads, [&](std::size_t task) {
            if (task == 0) detectRegions(reference, test, options, result);
            else if (task == 1) measureClasses(planes, options.thresholds, result.pixelClasses, result);
            else if (task == 2) measureExcess(reference, test, planes, options, result);
            else {
                const std::size_t term = task - 3;
                terms[term] = measureTerm(reference, test, shadingTerms[term].second, options.thresholds,
                                          result.pixelClasses);
            }
        });
        for (std::size_t term = 0; term < terms.size(); ++term) {
            if (terms[term]) result.classes->interiorTerms.emplace(shadingTerms[term].first, std::move(*terms[term]));
        }
    } else {
        result.overall = measure(planes, options.thresholds, options.threads);
    }

    Decision decision = decide(result.overall, options.thresholds);
    result.verdict = decision.verdict;
    result.reasons = std::move(decision.reasons);
    return result;
}

}  // namespace shadecheck::compare
