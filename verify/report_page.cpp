#include "verify/report_page.h"

#include "verify/shader_check.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <sstream>

#include "compare/number_format.h"
#include "report/svg_plot.h"
#include "verify/light_orbit.h"
#include "verify/provenance.h"
#include "verify/shader_check.h"
#include "verify/sweep.h"
#include "verify/verify_run.h"

namespace shadecheck::verify {

namespace {

// The sweep a report runs: few levels and warm frames, enough for the plot's shape
// (error falls with the level, time grows) in seconds rather than minutes.
const std::vector<int> reportSweepLevels{2, 4, 8, 16};
constexpr int reportSweepRepeat = 3;
const std::string reportSweepMetric = "overall.rms";

// Angles and peaks in captions: two decimals.
std::string caption(double value) { return compare::formatFixed(value, 2); }

void addSweep(report::HtmlReport& page, const scenes::Scene& scene, const std::string& path,
              const std::vector<scenes::ShadingMode>& modes, const scenes::ParseOptions& parse,
              const StagedProgress& progress) {
    SweepOptions options;
    options.modes = modes;
    options.levels = reportSweepLevels;
    options.repeat = reportSweepRepeat;
    options.parse = parse;
    const std::string stage = "sweep " + path;
    Sweep sweep = runSweep(path, options, [&](std::size_t done, std::size_t total) {
        if (progress) progress(stage, done, total);
    });
    markParetoFront(sweep, reportSweepMetric);
    page.addFigure(scene.sourceName,
                   "Accuracy against time: tessellation levels 2, 4, 8, 16 (median of " +
                       std::to_string(reportSweepRepeat) + " frames), Pareto front ringed",
                   report::svgPlot(plotSeries(sweep, reportSweepMetric), plotAxes(sweep, reportSweepMetric)));
}

// The scene at a tessellation level: the verified one at its own, else read from path again.
scenes::Scene sceneAtLevel(const scenes::Scene& verified, const std::string& path, scenes::ParseOptions parse,
                           int level) {
    if (level == verified.tessellationLevel) return verified;
    parse.tessellationLevel = level;
    return scenes::parseSceneFile(path, parse);
}

// The orbit's tessellation, why, and where its highlights go: --orbit-tessellation's
// level (no finer than the scene's), else the candidate where Gouraud's peak varies most
// (chooseOrbitLevel): on a fine mesh its highlight dims between vertices, on a coarse one
// it vanishes there, the lecture's point. When it shows at none of them, the finer
// levels are tried.
struct OrbitPlan {
    OrbitLevelChoice choice;
    std::string why;
};
OrbitPlan planOrbit(const scenes::Scene& verified, const std::string& path, const scenes::ParseOptions& parse,
                    std::optional<int> orbitTessellation, int frames, double highlightThreshold) {
    const int own = verified.tessellationLevel;
    std::vector<int> candidates = orbitLevelCandidates(verified);
    std::string why;
    if (orbitTessellation) {
        candidates = {std::min(*orbitTessellation, own)};
        why = *orbitTessellation < own ? "--orbit-tessellation, coarser than the cases above" : "the scene's";
    } else if (candidates.size() == 1) {
        why = verified.tessellationApplies() ? "the scene's" : "the scene has no tessellated shape";
    }
    LightOrbit probe;
    probe.frames = frames;
    const auto sceneAt = [&](int level) { return sceneAtLevel(verified, path, parse, level); };
    OrbitPlan plan{chooseOrbitLevel(candidates, sceneAt, probe), why};
    if (!plan.why.empty()) return plan;
    const auto levelsText = [](const OrbitLevelChoice& choice) {
        std::string text;
        for (const auto& [level, range] : choice.gouraudPeaks) {
            text += " " + std::to_string(level) + " (" + caption(range.low) + "-" + caption(range.high) + ")";
        }
        return text;
    };
    plan.why = "where Gouraud's peak specular varies most over the orbit, of levels" + levelsText(plan.choice);
    // Where Gouraud shows no highlight at the scene's level or any coarser one, a finer
    // mesh lets it flare and vanish: tried next, and said so.
    const bool unseen = std::all_of(plan.choice.gouraudPeaks.begin(), plan.choice.gouraudPeaks.end(),
                                    [&](const auto& entry) { return entry.second.high < highlightThreshold; });
    const std::vector<int> finer = finerOrbitLevels(verified);
    if (unseen && !finer.empty()) {
        OrbitLevelChoice finerChoice = chooseOrbitLevel(finer, sceneAt, probe);
        plan.why = "Gouraud shows no highlight at levels" + levelsText(plan.choice) +
                   "; finer, where its peak varies most, of levels" + levelsText(finerChoice);
        plan.choice = std::move(finerChoice);
    }
    return plan;
}

// The part of the frames an orbit keeps: the highlights' box with a margin of a quarter
// of its size on each side, at least a quarter of the frame each way (so that it shows
// the object around them), grown to the frame's aspect ratio and kept inside it. The
// whole frame when no highlight shows.
std::array<int, 4> orbitCrop(const std::optional<std::array<int, 4>>& highlights, int width, int height) {
    if (!highlights) return {0, 0, width - 1, height - 1};
    const auto [x0, y0, x1, y1] = *highlights;
    double w = std::max((x1 - x0 + 1) * 1.5, width / 4.0), h = std::max((y1 - y0 + 1) * 1.5, height / 4.0);
    // The frame's aspect: w / h = width / height, growing the short side.
    if (w * height < h * width) w = h * width / height; else h = w * height / width;
    const int cw = std::min(width, static_cast<int>(std::ceil(w))), ch = std::min(height, static_cast<int>(std::ceil(h)));
    const int left = std::clamp((x0 + x1 + 1 - cw) / 2, 0, width - cw), top = std::clamp((y0 + y1 + 1 - ch) / 2, 0, height - ch);
    return {left, top, left + cw - 1, top + ch - 1};
}

std::string cropText(const std::array<int, 4>& crop, int width, int height) {
    if (crop == std::array<int, 4>{0, 0, width - 1, height - 1}) return "the whole frame";
    return "pixels " + std::to_string(crop[0]) + ".." + std::to_string(crop[2]) + " x " + std::to_string(crop[1]) +
           ".." + std::to_string(crop[3]) + " of the frame, where the highlights go";
}

void addOrbit(report::HtmlReport& page, const scenes::Scene& verified, const std::string& path,
              const scenes::ParseOptions& parse, std::optional<int> orbitTessellation, int frames,
              const compare::DetectorOptions& detectors, std::vector<std::string>& notes,
              const StagedProgress& progress) {
    if (verified.lights.empty()) {
        notes.push_back("report: " + verified.sourceName + " has no light to orbit; no animation");
        return;
    }
    const std::string stage = "orbit " + verified.sourceName;
    if (progress) progress(stage, 0, static_cast<std::size_t>(frames));
    const OrbitPlan plan = planOrbit(verified, path, parse, orbitTessellation, frames, detectors.highlightThreshold);
    const int level = plan.choice.level;
    const scenes::Scene scene = sceneAtLevel(verified, path, parse, level);
    LightOrbit orbit;
    orbit.frames = frames;
    const std::vector<scenes::ShadingMode> modes{scenes::ShadingMode::gouraud, scenes::ShadingMode::phong};
    std::ostringstream lightText;
    lightText << scene.lights[0];
    const std::array<int, 4> crop = orbitCrop(plan.choice.highlights, scene.width, scene.height);
    const std::string motion =
        "Light 0 (" + lightText.str() + ") turns about the camera's vertical axis through the look-at point, from " +
        caption(-orbit.maxAzimuthDegrees) + " to " + caption(orbit.maxAzimuthDegrees) +
        " degrees (0: towards the eye), keeping its elevation. Gouraud shades the vertices and interpolates, Phong "
        "shades every pixel. Below, the specular term alone. Shown: " + cropText(crop, scene.width, scene.height) +
        ". Played back and forth; click a picture to zoom.";
    const std::size_t animation = page.addAnimation(
        scene.sourceName,
        "Light orbit: the first light swept across the front, " + std::to_string(frames) + " frames, tessellation " +
            std::to_string(level) + " (" + plan.why + ")",
        motion,
        {{"raster gouraud", "", true}, {"raster phong", "", true}, {"gouraud: specular term", "specular"},
         {"phong: specular term", "specular"}});
    page.setAnimationCrop(animation, crop[0], crop[1], crop[2], crop[3]);
    std::vector<double> gouraudPeaks, phongPeaks, exactPeaks;
    renderLightOrbit(
        scene, orbit, modes, true,
        [&](const OrbitFrame& frame) {
            const image::Frame* pictures[] = {&frame.renders[0].second, &frame.renders[1].second,
                                              &frame.renders[0].second, &frame.renders[1].second};
            std::string text = "light at " + caption(frame.azimuthDegrees) + " degrees; peak specular: gouraud " +
                               caption(frame.peakSpecular[0]) + ", phong " + caption(frame.peakSpecular[1]);
            if (frame.exactPeakSpecular) text += ", true surface " + caption(*frame.exactPeakSpecular);
            page.addAnimationFrame(animation, pictures, text);
            gouraudPeaks.push_back(frame.peakSpecular[0]);
            phongPeaks.push_back(frame.peakSpecular[1]);
            if (frame.exactPeakSpecular) exactPeaks.push_back(*frame.exactPeakSpecular);
        },
        [&](std::size_t done, std::size_t total) {
            if (progress) progress(stage, done, total);
        });
    // The caption's claims are the frames' own figures.
    const std::optional<PeakRange> exact =
        exactPeaks.empty() ? std::nullopt : std::optional<PeakRange>(rangeOf(exactPeaks));
    page.setAnimationCaption(animation, orbitSummary(rangeOf(gouraudPeaks), rangeOf(phongPeaks), exact,
                                                     detectors.highlightThreshold) +
                                            " " + motion);
}

}  // namespace

void addVerifiedCase(report::HtmlReport& page, const compare::SuiteCase& verified, const CaseFrames* frames) {
    if (frames) {
        page.addCase(verified, frames->exact, frames->raster, "model", frames->withEffects);
    } else {
        page.addCase(verified);
    }
}

std::filesystem::path reportPagePath(const std::filesystem::path& directory) { return directory / "index.html"; }

std::filesystem::path writeReportPage(const report::HtmlReport& page, const std::filesystem::path& directory,
                                      image::OutputSet& outputs) {
    const std::filesystem::path path = reportPagePath(directory);
    outputs.write(path, [&page](const std::filesystem::path& file) { page.write(file); }, true);
    return path;
}

compare::SuiteReport buildReport(report::HtmlReport& page, const std::vector<SceneInput>& inputs,
                                 const VerifySettings& given, const ReportExtras& extras,
                                 std::vector<std::string>& notes, const StagedProgress& progress) {
    KnownBugTally tally;
    VerifySettings settings = given;
    if (settings.shader && !settings.knownBugs) settings.knownBugs = &tally;
    compare::SuiteReport suite;
    if (extras.orbitFrames && *extras.orbitFrames > maxReportOrbitFrames) {
        notes.push_back("report: --orbit-light " + std::to_string(*extras.orbitFrames) + " capped at " +
                        std::to_string(maxReportOrbitFrames) +
                        " frames, so that the page stays loadable (every frame adds four pictures per scene)");
    }
    Verifier verifier;
    suite.provenance = runProvenance();
    page.setProvenance(suite.provenance);
    if (settings.shader) verifier.rasterizer().buildUserProgram(*settings.shader);
    // The page shows the effects the rasterizer cannot, beside the cases that leave them out.
    VerifySettings shown = settings;
    shown.keepEffectsFrame = true;
    for (const SceneInput& input : inputs) {
        const std::vector<compare::SuiteCase> notRun = casesNotRun(input, settings);
        if (!notRun.empty()) {
            for (const compare::SuiteCase& c : notRun) addVerifiedCase(page, c, nullptr);
            suite.cases.insert(suite.cases.end(), notRun.begin(), notRun.end());
            continue;
        }
        const auto draw = [&page](const compare::SuiteCase& c, const CaseFrames& frames) {
            addVerifiedCase(page, c, &frames);
        };
        for (compare::SuiteCase& c : verifier.verify(*input.scene, shown, draw)) {
            dropPixelClasses(c);
            suite.cases.push_back(std::move(c));
        }
        if (extras.orbitFrames) {
            addOrbit(page, *input.scene, input.path, extras.parse, extras.orbitTessellation,
                     std::min(*extras.orbitFrames, maxReportOrbitFrames), settings.detectors, notes, progress);
        }
        if (extras.sweep) addSweep(page, *input.scene, input.path, settings.modes, extras.parse, progress);
    }
    if (settings.knownBugs == &tally) {
        const std::string summary = tally.summary(settings.shader->shaderInterface);
        if (!summary.empty()) suite.notes.push_back(summary);
    }
    page.setRunNotes(suite.notes);
    return suite;
}

}  // namespace shadecheck::verify
