#include "verify/verifier.h"

#include <future>

#include "compare/compare.h"
#include "compare/finite_check.h"
#include "image/sha256.h"
#include "raytrace/tracer.h"
#include "shading/precision_budget.h"
#include "verify/clock.h"
#include "verify/gates.h"
#include "verify/provenance.h"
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
    const double ms = msSince(start);
    std::optional<compare::NonFiniteChannels> nonFinite = compare::findNonFinite(frame);
    return {std::move(frame), ms, std::move(nonFinite)};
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

// Trace exact, and what the effects left out change; the modes' traces are the caller's.
SceneReferences traceExact(const scenes::Scene& scene, const VerifySettings& settings) {
    SceneReferences references{scene.effects.restrictedTo(settings.tracedEffects),
                               traceTimed(scene, raytrace::TraceShading::exact, settings.tracedEffects),
                               std::nullopt,
                               {}};
    if (references.traced != scene.effects) {
        TracedFrame all = traceTimed(scene, raytrace::TraceShading::exact, scenes::Effects::all());
        LeftOutEffects effects{all.ms, 0.0, {}, all.nonFinite, std::nullopt};
        effects.result = compareTimed(all.frame, references.exact.frame,
                                      compareOptions(visibleDifference, settings.detectors, compare::DetectorSet::effects),
                                      effects.compareMs);
        if (settings.keepEffectsFrame) effects.frame = std::move(all.frame);
        references.effects = std::move(effects);
    }
    return references;
}

}  // namespace

void checkUserProgram(VerifySettings& settings, const raster::UserProgram& program) {
    settings.modes = {scenes::ShadingMode::phong};
    settings.shader = &program;
}

std::string caseName(const VerifySettings& settings, scenes::ShadingMode mode) {
    return settings.shader ? "shader" : std::string(scenes::toString(mode));
}

SceneReferences traceReferences(const scenes::Scene& scene, const VerifySettings& settings) {
    SceneReferences references = traceExact(scene, settings);
    for (ShadingMode mode : settings.modes) {
        references.byMode.emplace_back(mode, traceTimed(scene, raytrace::traceShadingFor(mode), settings.tracedEffects));
    }
    return references;
}

void dropPixelClasses(compare::SuiteCase& verified) {
    for (compare::NamedComparison& comparison : verified.comparisons) {
        compare::PixelClasses().swap(comparison.result.pixelClasses);
    }
}

std::vector<compare::SuiteCase> Verifier::verify(const scenes::Scene& scene, const VerifySettings& settings,
                                                 const CaseSink& sink) {
    // The traces do not need the rasterizer: each case's trace runs on a second thread
    // while this one rasterizes (the first case's, trace exact too, beside loading GL and
    // compiling the program). Still at most three frames are held at once.
    std::optional<SceneReferences> references;
    std::vector<compare::SuiteCase> cases;
    for (std::size_t m = 0; m < settings.modes.size(); ++m) {
        const ShadingMode mode = settings.modes[m];
        // Only this task touches references until get() returns (the future orders it).
        std::future<TracedFrame> tracing = std::async(std::launch::async, [&scene, &settings, &references, mode] {
            if (!references) references = traceExact(scene, settings);
            return traceTimed(scene, raytrace::traceShadingFor(mode), settings.tracedEffects);
        });
        RasterFrame rasterFrame = rasterize(scene, mode, settings);
        const TracedFrame trace = tracing.get();
        cases.push_back(verifyCase(scene, *references, mode, trace, std::move(rasterFrame), m == 0, settings, sink));
    }
    return cases;
}

std::vector<compare::SuiteCase> Verifier::verify(const scenes::Scene& scene, const SceneReferences& references,
                                                 const VerifySettings& settings, const CaseSink& sink) {
    std::vector<compare::SuiteCase> cases;
    for (std::size_t m = 0; m < references.byMode.size(); ++m) {
        const auto& [mode, trace] = references.byMode[m];
        cases.push_back(verifyCase(scene, references, mode, trace, rasterize(scene, mode, settings), m == 0, settings, sink));
    }
    return cases;
}

compare::SuiteCase Verifier::verifyMode(const scenes::Scene& scene, const SceneReferences& references,
                                        std::size_t modeIndex, const VerifySettings& settings, const CaseSink& sink) {
    const auto& [mode, trace] = references.byMode.at(modeIndex);
    return verifyCase(scene, references, mode, trace, rasterize(scene, mode, settings), modeIndex == 0, settings, sink);
}

Verifier::RasterFrame Verifier::rasterize(const scenes::Scene& scene, ShadingMode mode, const VerifySettings& settings) {
    Clock::time_point start = Clock::now();
    image::Frame frame = settings.shader ? raster.renderUserProgram(scene, *settings.shader) : raster.render(scene, mode);
    return {std::move(frame), msSince(start)};
}

compare::SuiteCase Verifier::verifyCase(const scenes::Scene& scene, const SceneReferences& references,
                                        ShadingMode mode, const TracedFrame& trace, RasterFrame rastered,
                                        bool firstOfScene, const VerifySettings& settings, const CaseSink& sink) {
    const scenes::Effects& traced = references.traced;
    const TracedFrame& exact = references.exact;
    const std::optional<LeftOutEffects>& effects = references.effects;
    const compare::Gate budget = budgetGate(scene);

    compare::SuiteCase c;
    c.suite = scene.sourceName;
    c.name = caseName(settings, mode);
    c.provenance = caseProvenance(scene, mode, raster);
    const std::string modeName(scenes::toString(mode));
    const raster::UserProgram* shader = settings.shader;
    const std::string tested = shader ? "shader " + shader->fragment.path : "raster " + modeName;
    if (shader) {
        // The user's program, not ours: the texts as read (vertex, then fragment).
        c.provenance.set("shader.file", shader->fragment.path);
        c.provenance.set("shader.sha256", image::sha256Hex(shader->vertex.text + shader->fragment.text));
    }

    const image::Frame& rasterFrame = rastered.frame;
    // Each stage's own wall time. The raster frame is rendered while the case's traces
    // run (Verifier::verify), so a case takes less than its stages' sum. The scene's
    // one-off renders are charged to its first case.
    c.timingsMs.emplace_back("raster", rastered.ms);
    c.timingsMs.emplace_back("trace", trace.ms);
    if (firstOfScene) {
        c.timingsMs.emplace_back("trace exact", exact.ms);
        if (effects) c.timingsMs.emplace_back("trace effects", effects->traceMs);
    }

    double compareMs = firstOfScene && effects ? effects->compareMs : 0.0;
    compare::CompareOptions implementation = compareOptions(budget.value, settings.detectors);
    implementation.specularRelativeError = shading::specularRelativeBudget(scene.maxShininess());
    // The two comparisons read the same frames and write nothing shared: the model error
    // is measured on a second thread beside the implementation error. compareMs counts
    // the wall time of both.
    Clock::time_point start = Clock::now();
    std::future<compare::Result> model = std::async(std::launch::async, [&] {
        return compare::compare(exact.frame, rasterFrame, compareOptions(visibleDifference, settings.detectors));
    });
    compare::Result implementationError = compare::compare(trace.frame, rasterFrame, implementation);
    compare::Result modelError = model.get();
    compareMs += msSince(start);
    c.comparisons.push_back({"implementation", "trace " + modeName, tested, std::move(implementationError)});
    c.comparisons.push_back({"model", "trace exact", tested, std::move(modelError)});
    if (effects) {
        const std::string leftOut = scenes::toString(scene.effects.without(traced));
        c.comparisons.push_back({"effects", "trace exact with " + scenes::toString(scene.effects),
                                 "trace exact with " + scenes::toString(traced), effects->result});
        c.notes.push_back("left out of the traced images (the rasterizer cannot show them): " + leftOut +
                          "; what they add is comparison 'effects'");
    }
    c.timingsMs.emplace_back("compare", compareMs);
    c.notes.push_back("traced effects: " + scenes::toString(traced));

    const compare::Gate builtIn[] = {budget, seamGate(scene)};
    compare::applyGates(c, builtIn);
    std::vector<NonFiniteFinding> findings = {{"raster", compare::findNonFinite(rasterFrame)},
                                              {"trace", trace.nonFinite},
                                              {"exact", exact.nonFinite}};
    if (effects) findings.emplace_back("exact with effects", effects->nonFinite);
    c.gates.push_back(finiteFramesOutcome(findings));
    compare::applyGates(c, expectedGates(scene, mode));
    compare::applyGates(c, settings.gates);
    if (shader) addShaderFindings(c, scene, *shader, raster, rasterFrame, trace.frame, settings.knownBugs);

    const image::Frame* withEffects = effects && effects->frame ? &*effects->frame : nullptr;
    if (sink) sink(c, CaseFrames{rasterFrame, trace.frame, exact.frame, withEffects});
    return c;
}

}  // namespace shadecheck::verify
