#include "verify/verifier.h"


#include "compare/compare.h"
#include "raytrace/tracer.h"
#include "shading/precision_budget.h"
#include "verify/clock.h"
#include "verify/gates.h"
#include "verify/shader_check.h"

namespace shadecheck::verify {

namespace {

using scenes::ShadingMode;

TracedFrame traceTimed(const scenes::Scene& scene, raytrace::TraceShading shading, const scenes::Effects& effects) {
    raytrace::TraceOptions options;
    options.shading = shading;
    options.allowedEffects = effects;
    Clock::time_point start = Clock::now();
    image::Frame frame = raytrace::trace(scene, options);
    return {std::move(frame), msSince(start)};
}

compare::CompareOptions compareOptions(double pixelThreshold, const compare::DetectorOptions& detectors,
                                       compare::DetectorSet detect = compare::DetectorSet::shading) {
    compare::CompareOptions options;
    options.detect = detect;
    options.thresholds.fail = pixelThreshold;
    options.thresholds.warn = pixelThreshold;
    options.detectors = detectors;
    return options;
}

compare::Result compareTimed(const image::Frame& reference, const image::Frame& test,
                             const compare::CompareOptions& options, double& ms) {
    Clock::time_point start = Clock::now();
    compare::Result result = compare::compare(reference, test, options);
    ms += msSince(start);
    return result;
}

// Thresholds for the comparisons' pixel counts (fail_pixels): the budget itself for the
// implementation error, one 8-bit level for what a viewer would see.
constexpr double visibleDifference = 1.0 / 255.0;

}  // namespace

void checkUserProgram(VerifySettings& settings, const raster::UserProgram& program) {
    settings.modes = {scenes::ShadingMode::phong};
    settings.shader = &program;
}

std::string caseName(const VerifySettings& settings, scenes::ShadingMode mode) {
    return settings.shader ? "shader" : std::string(scenes::toString(mode));
}

SceneReferences traceReferences(const scenes::Scene& scene, const VerifySettings& settings) {
    SceneReferences references{scene.effects.restrictedTo(settings.tracedEffects),
                               traceTimed(scene, raytrace::TraceShading::exact, settings.tracedEffects),
                               std::nullopt,
                               {}};
    if (references.traced != scene.effects) {
        references.exactWithEffects = traceTimed(scene, raytrace::TraceShading::exact, scenes::Effects::all());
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
    std::vector<compare::SuiteCase> cases;
    for (std::size_t m = 0; m < references.byMode.size(); ++m) {
        std::optional<CaseFrames> caseFrames;
        cases.push_back(verifyMode(scene, references, m, settings, frames ? &caseFrames : nullptr));
        // Rendered once per scene; charged to the first case so that the cases' times
        // add up to the run's.
        if (m > 0) {
            std::erase_if(cases.back().timingsMs,
                          [](const auto& t) { return t.first == "trace exact" || t.first == "trace effects"; });
        }
        if (frames) frames->push_back(std::move(*caseFrames));
    }
    return cases;
}

compare::SuiteCase Verifier::verifyMode(const scenes::Scene& scene, const SceneReferences& references,
                                        std::size_t modeIndex, const VerifySettings& settings,
                                        std::optional<CaseFrames>* frames) {
    const scenes::Effects& traced = references.traced;
    const TracedFrame& exact = references.exact;
    const std::optional<TracedFrame>& exactWithEffects = references.exactWithEffects;
    const auto& [mode, trace] = references.byMode.at(modeIndex);
    const compare::Gate budget = budgetGate(scene);

    compare::SuiteCase c;
    c.suite = scene.sourceName;
    c.name = caseName(settings, mode);
    const std::string modeName(scenes::toString(mode));
    const raster::UserProgram* shader = settings.shader;
    const std::string tested = shader ? "shader " + shader->fragment.path : "raster " + modeName;

    Clock::time_point start = Clock::now();
    image::Frame rasterFrame = shader ? raster.renderUserProgram(scene, *shader) : raster.render(scene, mode);
    c.timingsMs.emplace_back("raster", msSince(start));
    c.timingsMs.emplace_back("trace", trace.ms);
    c.timingsMs.emplace_back("trace exact", exact.ms);
    if (exactWithEffects) c.timingsMs.emplace_back("trace effects", exactWithEffects->ms);

    double compareMs = 0.0;
    compare::CompareOptions implementation = compareOptions(budget.value, settings.detectors);
    implementation.specularRelativeError = shading::specularRelativeBudget(scene.maxShininess());
    c.comparisons.push_back({"implementation", "trace " + modeName, tested,
                             compareTimed(trace.frame, rasterFrame, implementation, compareMs)});
    c.comparisons.push_back({"model", "trace exact", tested,
                             compareTimed(exact.frame, rasterFrame, compareOptions(visibleDifference, settings.detectors),
                                          compareMs)});
    if (exactWithEffects) {
        const std::string leftOut = scenes::toString(scene.effects.without(traced));
        c.comparisons.push_back({"effects", "trace exact with " + scenes::toString(scene.effects),
                                 "trace exact with " + scenes::toString(traced),
                                 compareTimed(exactWithEffects->frame, exact.frame,
                                              compareOptions(visibleDifference, settings.detectors,
                                                             compare::DetectorSet::effects),
                                              compareMs)});
        c.notes.push_back("left out of the traced images (the rasterizer cannot show them): " + leftOut +
                          "; what they add is comparison 'effects'");
    }
    c.timingsMs.emplace_back("compare", compareMs);
    c.notes.push_back("traced effects: " + scenes::toString(traced));

    const compare::Gate builtIn[] = {budget, seamGate(scene)};
    compare::applyGates(c, builtIn);
    c.gates.push_back(finiteFramesOutcome(
        {{"raster", &rasterFrame},
         {"trace", &trace.frame},
         {"exact", &exact.frame},
         {"exact with effects", exactWithEffects ? &exactWithEffects->frame : nullptr}}));
    compare::applyGates(c, expectedGates(scene, mode));
    compare::applyGates(c, settings.gates);
    if (shader) addShaderFindings(c, scene, *shader, raster, rasterFrame, trace.frame);

    if (frames) frames->emplace(CaseFrames{std::move(rasterFrame), trace.frame, exact.frame});
    return c;
}

}  // namespace shadecheck::verify
