#include "cli/verify.h"

#include <chrono>
#include <cstdio>

#include "compare/compare.h"
#include "compare/finite_check.h"
#include "compare/metrics.h"
#include "raytrace/tracer.h"
#include "shading/precision_budget.h"

namespace shadecheck::cli {

namespace {

using Clock = std::chrono::steady_clock;
using scenes::ShadingMode;

double msSince(Clock::time_point start) {
    return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

std::string g(double value) {
    char buffer[64];
    std::snprintf(buffer, sizeof buffer, "%.6g", value);
    return buffer;
}

TracedFrame traceTimed(const scenes::Scene& scene, raytrace::TraceShading shading, const scenes::Effects& effects) {
    raytrace::TraceOptions options;
    options.shading = shading;
    options.allowedEffects = effects;
    Clock::time_point start = Clock::now();
    image::Frame frame = raytrace::trace(scene, options);
    return {std::move(frame), msSince(start)};
}

compare::Result compareTimed(const image::Frame& reference, const image::Frame& test, double pixelThreshold,
                             const compare::DetectorOptions& detectors, double& ms) {
    compare::CompareOptions options;
    options.thresholds.fail = pixelThreshold;
    options.thresholds.warn = pixelThreshold;
    options.detectors = detectors;
    Clock::time_point start = Clock::now();
    compare::Result result = compare::compare(reference, test, options);
    ms += msSince(start);
    return result;
}

// A rendered frame with a NaN or an infinity in any layer is broken, whatever the
// comparisons make of it (they only look at the compared channels).
compare::GateOutcome finiteFramesOutcome(std::initializer_list<std::pair<const char*, const image::Frame*>> frames) {
    compare::GateOutcome outcome;
    outcome.gate.metric = "non_finite_values";
    outcome.gate.op = compare::GateOp::equal;
    outcome.gate.value = 0.0;
    outcome.gate.origin = "built in";
    double total = 0.0;
    std::string first;
    for (const auto& [name, frame] : frames) {
        if (!frame) continue;
        if (auto found = compare::findNonFinite(*frame)) {
            total += static_cast<double>(found->values);
            if (first.empty()) {
                first = std::string(name) + " " + found->channel + " = " + g(found->value) + " at (" +
                        std::to_string(found->x) + ", " + std::to_string(found->y) + ")";
            }
        }
    }
    outcome.measured = total;
    outcome.verdict = total == 0.0 ? compare::Verdict::pass : compare::Verdict::fail;
    outcome.text = "no NaN or Inf in any layer of any frame: ";
    outcome.text += total == 0.0 ? "none" : g(total) + " values, the first " + first;
    return outcome;
}

// Thresholds for the comparisons' pixel counts (fail_pixels): the budget itself for the
// implementation error, one 8-bit level for what a viewer would see.
constexpr double visibleDifference = 1.0 / 255.0;

}  // namespace

compare::Gate resolveComparison(compare::Gate gate) {
    if (!gate.comparison.empty()) return gate;
    bool detector = gate.metric.starts_with("missed_highlight.") || gate.metric.starts_with("smeared_highlight.") ||
                    gate.metric.starts_with("faceting.");
    gate.comparison = detector ? "model" : "implementation";
    return gate;
}

std::vector<compare::Gate> expectedGates(const scenes::Scene& scene, ShadingMode mode) {
    std::vector<compare::Gate> gates;
    for (const scenes::Expectation& e : scene.expectations) {
        if (e.mode != mode) continue;
        compare::GateMetric metric = compare::parseGateMetric(e.metric);
        compare::Gate gate;
        gate.comparison = metric.comparison;
        gate.metric = metric.metric;
        gate.op = *compare::parseGateOp(scenes::toString(e.op));
        gate.value = e.value;
        gate.origin = e.location.toString();
        gates.push_back(resolveComparison(gate));
    }
    return gates;
}

SceneReferences traceReferences(const scenes::Scene& scene, const VerifySettings& settings) {
    SceneReferences references{scene.effects.restrictedTo(settings.tracedEffects),
                               traceTimed(scene, raytrace::TraceShading::exact, settings.tracedEffects),
                               std::nullopt,
                               {}};
    if (scenes::toString(references.traced) != scenes::toString(scene.effects)) {
        references.exactWithEffects = traceTimed(scene, raytrace::TraceShading::exact, {true, true, true, true});
    }
    for (ShadingMode mode : settings.modes) {
        references.byMode.emplace_back(mode, traceTimed(scene, raytrace::traceShadingFor(mode), settings.tracedEffects));
    }
    return references;
}

std::vector<compare::SuiteCase> Verifier::verify(const scenes::Scene& scene, const VerifySettings& settings,
                                                 std::vector<CaseFrames>* frames) {
    return verify(scene, traceReferences(scene, settings), settings, frames);
}

std::vector<compare::SuiteCase> Verifier::verify(const scenes::Scene& scene, const SceneReferences& references,
                                                 const VerifySettings& settings, std::vector<CaseFrames>* frames) {
    const scenes::Effects& traced = references.traced;
    const TracedFrame& exact = references.exact;
    const std::optional<TracedFrame>& exactWithEffects = references.exactWithEffects;

    const double budget = shading::implementationErrorBudget(scene.maxShininess(), scene.lightingScale());
    compare::Gate budgetGate;
    budgetGate.comparison = "implementation";
    budgetGate.metric = "interior.max";
    budgetGate.op = compare::GateOp::lessEqual;
    budgetGate.value = budget;
    budgetGate.origin = "budget (1e-5 + 5e-7 s) max(A, 1) with s = " + g(scene.maxShininess()) +
                        ", A = " + g(scene.lightingScale()) + ": docs/PRECISION.md";

    std::vector<compare::SuiteCase> cases;
    for (const auto& [mode, trace] : references.byMode) {
        compare::SuiteCase c;
        c.suite = scene.sourceName;
        c.name = std::string(scenes::toString(mode));
        const std::string modeName = c.name;

        raster::RasterTimings rasterTimings;
        Clock::time_point start = Clock::now();
        image::Frame rasterFrame = raster.render(scene, mode, &rasterTimings);
        c.timingsMs.emplace_back("raster", msSince(start));
        c.timingsMs.emplace_back("trace", trace.ms);
        if (cases.empty()) {
            // Rendered once per scene; charged to its first case so that the cases'
            // times add up to the run's.
            c.timingsMs.emplace_back("trace exact", exact.ms);
            if (exactWithEffects) c.timingsMs.emplace_back("trace effects", exactWithEffects->ms);
        }

        double compareMs = 0.0;
        c.comparisons.push_back({"implementation", "trace " + modeName, "raster " + modeName,
                                 compareTimed(trace.frame, rasterFrame, budget, settings.detectors, compareMs)});
        c.comparisons.push_back({"model", "trace exact", "raster " + modeName,
                                 compareTimed(exact.frame, rasterFrame, visibleDifference, settings.detectors,
                                              compareMs)});
        if (exactWithEffects) {
            const std::string leftOut = scenes::toString(scene.effects.restrictedTo(
                {!traced.attenuation, !traced.shadows, !traced.reflection, !traced.spotLights}));
            c.comparisons.push_back({"effects", "trace exact with " + scenes::toString(scene.effects),
                                     "trace exact with " + scenes::toString(traced),
                                     compareTimed(exactWithEffects->frame, exact.frame, visibleDifference,
                                                  settings.detectors, compareMs)});
            c.notes.push_back("left out of the traced images (the rasterizer cannot show them): " + leftOut +
                              "; what they add is comparison 'effects'");
        }
        c.timingsMs.emplace_back("compare", compareMs);
        c.notes.push_back("traced effects: " + scenes::toString(traced));

        std::vector<compare::Gate> gates{budgetGate};
        compare::applyGates(c, gates);
        c.gates.push_back(finiteFramesOutcome({{"raster", &rasterFrame},
                                               {"trace", &trace.frame},
                                               {"exact", &exact.frame},
                                               {"exact with effects",
                                                exactWithEffects ? &exactWithEffects->frame : nullptr}}));
        compare::applyGates(c, expectedGates(scene, mode));
        compare::applyGates(c, settings.gates);

        if (frames) frames->push_back({std::move(rasterFrame), trace.frame, exact.frame});
        cases.push_back(std::move(c));
    }
    return cases;
}

}  // namespace shadecheck::cli
