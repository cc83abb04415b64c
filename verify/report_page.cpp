#include "verify/report_page.h"

#include "verify/shader_check.h"

#include <algorithm>
#include <array>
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

// The orbit of scene, read from path again when orbitTessellation asks for a coarser
// mesh than the scene's: on a fine mesh Gouraud's highlight dims between vertices, on a
// coarse one it vanishes there, which is the lecture's point.
void addOrbit(report::HtmlReport& page, const scenes::Scene& verified, const std::string& path,
              scenes::ParseOptions parse, std::optional<int> orbitTessellation, int frames,
              std::vector<std::string>& notes, const StagedProgress& progress) {
    const bool coarser = orbitTessellation && *orbitTessellation < verified.tessellationLevel;
    if (coarser) parse.tessellationLevel = *orbitTessellation;
    const scenes::Scene scene = coarser ? scenes::parseSceneFile(path, parse) : verified;
    if (scene.lights.empty()) {
        notes.push_back("report: " + scene.sourceName + " has no light to orbit; no animation");
        return;
    }
    LightOrbit orbit;
    orbit.frames = frames;
    const std::vector<scenes::ShadingMode> modes{scenes::ShadingMode::gouraud, scenes::ShadingMode::phong};
    std::ostringstream lightText;
    lightText << scene.lights[0];
    const std::size_t animation = page.addAnimation(
        scene.sourceName,
        "Light orbit: the first light swept across the front, " + std::to_string(frames) + " frames, tessellation " +
            std::to_string(scene.tessellationLevel) + (coarser ? " (coarser than the cases above)" : ""),
        "Light 0 (" + lightText.str() + ") turns about the camera's vertical axis through the look-at point, from " +
            caption(-orbit.maxAzimuthDegrees) + " to " + caption(orbit.maxAzimuthDegrees) +
            " degrees (0: towards the eye), keeping its elevation. Gouraud shades the vertices and interpolates, "
            "so its highlight flares up where a vertex meets the lobe and vanishes between them; Phong shades "
            "every pixel, so its highlight glides. Below, the specular term alone. Played back and forth; "
            "click a picture to zoom.",
        {{"raster gouraud", ""}, {"raster phong", ""}, {"gouraud: specular term", "specular"},
         {"phong: specular term", "specular"}});
    const std::string stage = "orbit " + scene.sourceName;
    std::optional<std::array<int, 4>> highlights;  // over every frame
    renderLightOrbit(
        scene, orbit, modes, true,
        [&](const OrbitFrame& frame) {
            const image::Frame* pictures[] = {&frame.renders[0].second, &frame.renders[1].second,
                                              &frame.renders[0].second, &frame.renders[1].second};
            std::string text = "light at " + caption(frame.azimuthDegrees) + " degrees; peak specular: gouraud " +
                               caption(frame.peakSpecular[0]) + ", phong " + caption(frame.peakSpecular[1]);
            if (frame.exactPeakSpecular) text += ", true surface " + caption(*frame.exactPeakSpecular);
            page.addAnimationFrame(animation, pictures, text);
            if (frame.highlightBox) {
                const auto& b = *frame.highlightBox;
                if (!highlights) highlights = b;
                auto& h = *highlights;
                h = {std::min(h[0], b[0]), std::min(h[1], b[1]), std::max(h[2], b[2]), std::max(h[3], b[3])};
            }
        },
        [&](std::size_t done, std::size_t total) {
            if (progress) progress(stage, done, total);
        });
    // The page opens the animation framing where the highlights went.
    if (highlights) page.setAnimationFocus(animation, (*highlights)[0], (*highlights)[1], (*highlights)[2], (*highlights)[3]);
}

}  // namespace

void addVerifiedCase(report::HtmlReport& page, const compare::SuiteCase& verified, const CaseFrames* frames) {
    if (frames) {
        page.addCase(verified, frames->exact, frames->raster, "model");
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
    Verifier verifier;
    suite.provenance = runProvenance();
    page.setProvenance(suite.provenance);
    if (settings.shader) verifier.rasterizer().buildUserProgram(*settings.shader);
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
        for (compare::SuiteCase& c : verifier.verify(*input.scene, settings, draw)) {
            dropPixelClasses(c);
            suite.cases.push_back(std::move(c));
        }
        if (extras.orbitFrames) {
            addOrbit(page, *input.scene, input.path, extras.parse, extras.orbitTessellation, *extras.orbitFrames,
                     notes, progress);
        }
        if (extras.sweep) addSweep(page, *input.scene, input.path, settings.modes, extras.parse, progress);
    }
    if (settings.knownBugs == &tally) {
        const std::string summary = tally.summary(settings.shader->shaderInterface);
        if (!summary.empty()) suite.notes.push_back(summary);
    }
    return suite;
}

}  // namespace shadecheck::verify
