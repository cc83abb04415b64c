#include "cli/report_command.h"

#include <algorithm>
#include <array>
#include <cstdio>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>

#include "bench/sweep/light_orbit.h"
#include "bench/sweep/sweep.h"
#include "cli/exit_codes.h"
#include "cli/progress_bar.h"
#include "cli/scene_options.h"
#include "compare/suite_report.h"
#include "compare/svg_plot.h"
#include "image/image_error.h"
#include "scenes/parser.h"
#include "scenes/tessellation.h"

namespace shadecheck::cli {

namespace {

struct ReportCommandOptions {
    std::vector<std::string> scenes;
    SceneOptions parse;
    std::vector<std::string> modes{"flat", "gouraud", "phong"};
    std::string output;
    bool sweep = false;
    std::optional<int> orbitFrames;
    std::optional<int> orbitTessellation;
    bool quiet = false;
};

// The sweep a report runs: few levels and warm frames, enough for the plot's shape
// (error falls with the level, time grows) in seconds rather than minutes.
const std::vector<int> reportSweepLevels{2, 4, 8, 16};
constexpr int reportSweepRepeat = 3;
const std::string reportSweepMetric = "overall.rms";

std::string g(double value) {
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%.2f", value);
    return buffer;
}

std::vector<scenes::ShadingMode> parseModes(const std::vector<std::string>& words) {
    std::vector<scenes::ShadingMode> modes;
    for (const std::string& word : words) {
        auto mode = scenes::parseShadingMode(word);
        if (!mode) throw CLI::ValidationError("--modes", "expected flat, gouraud or phong, got '" + word + "'");
        modes.push_back(*mode);
    }
    return modes;
}

void addSweep(compare::HtmlReport& page, const scenes::Scene& scene, const std::string& path,
              const std::vector<scenes::ShadingMode>& modes, const scenes::ParseOptions& parse) {
    bench::SweepOptions options;
    options.modes = modes;
    options.levels = reportSweepLevels;
    options.repeat = reportSweepRepeat;
    options.parse = parse;
    bench::Sweep sweep;
    {
        ProgressBar bar("sweep " + path);
        sweep = bench::runSweep(path, options, [&bar](std::size_t done, std::size_t total) { bar.update(done, total); });
    }
    bench::markParetoFront(sweep, reportSweepMetric);
    page.addFigure(scene.sourceName,
                   "Accuracy against time: tessellation levels 2, 4, 8, 16 (median of " +
                       std::to_string(reportSweepRepeat) + " frames), Pareto front ringed",
                   compare::svgPlot(bench::plotSeries(sweep, reportSweepMetric),
                                    bench::plotAxes(sweep, reportSweepMetric)));
}

// The orbit of scene, read from path again when orbitTessellation asks for a coarser
// mesh than the scene's: on a fine mesh Gouraud's highlight dims between vertices, on a
// coarse one it vanishes there, which is the lecture's point.
void addOrbit(compare::HtmlReport& page, const scenes::Scene& verified, const std::string& path,
              scenes::ParseOptions parse, std::optional<int> orbitTessellation, int frames) {
    const bool coarser = orbitTessellation && *orbitTessellation < verified.tessellationLevel;
    if (coarser) parse.tessellationLevel = *orbitTessellation;
    const scenes::Scene scene = coarser ? scenes::parseSceneFile(path, parse) : verified;
    if (scene.lights.empty()) {
        std::cerr << "report: " << scene.sourceName << " has no light to orbit; no animation\n";
        return;
    }
    bench::LightOrbit orbit;
    orbit.frames = frames;
    const std::vector<scenes::ShadingMode> modes{scenes::ShadingMode::gouraud, scenes::ShadingMode::phong};
    std::ostringstream lightText;
    lightText << scene.lights[0];
    const std::size_t animation = page.addAnimation(
        scene.sourceName,
        "Light orbit: the first light swept across the front, " + std::to_string(frames) + " frames, tessellation " +
            std::to_string(scene.tessellationLevel) + (coarser ? " (coarser than the cases above)" : ""),
        "Light 0 (" + lightText.str() + ") turns about the camera's vertical axis through the look-at point, from " +
            g(-orbit.maxAzimuthDegrees) + " to " + g(orbit.maxAzimuthDegrees) +
            " degrees (0: towards the eye), keeping its elevation. Gouraud shades the vertices and interpolates, "
            "so its highlight flares up where a vertex meets the lobe and vanishes between them; Phong shades "
            "every pixel, so its highlight glides. Below, the specular term alone. Played back and forth; "
            "click a picture to zoom.",
        {{"raster gouraud", ""}, {"raster phong", ""}, {"gouraud: specular term", "specular"},
         {"phong: specular term", "specular"}});
    ProgressBar bar("orbit " + scene.sourceName);
    std::optional<std::array<int, 4>> highlights;  // over every frame
    bench::renderLightOrbit(
        scene, orbit, modes, true,
        [&](const bench::OrbitFrame& frame) {
            const image::Frame* pictures[] = {&frame.renders[0].second, &frame.renders[1].second,
                                              &frame.renders[0].second, &frame.renders[1].second};
            std::string caption = "light at " + g(frame.azimuthDegrees) + " degrees; peak specular: gouraud " +
                                  g(frame.peakSpecular[0]) + ", phong " + g(frame.peakSpecular[1]);
            if (frame.exactPeakSpecular) caption += ", true surface " + g(*frame.exactPeakSpecular);
            page.addAnimationFrame(animation, pictures, caption);
            if (frame.highlightBox) {
                const auto& b = *frame.highlightBox;
                if (!highlights) highlights = b;
                auto& h = *highlights;
                h = {std::min(h[0], b[0]), std::min(h[1], b[1]), std::max(h[2], b[2]), std::max(h[3], b[3])};
            }
        },
        [&bar](std::size_t done, std::size_t total) { bar.update(done, total); });
    // The page opens the animation framing where the highlights went.
    if (highlights) page.setAnimationFocus(animation, (*highlights)[0], (*highlights)[1], (*highlights)[2], (*highlights)[3]);
}

}  // namespace

void addVerifiedCases(compare::HtmlReport& page, std::span<const compare::SuiteCase> cases,
                      std::span<const CaseFrames> frames) {
    for (std::size_t i = 0; i < cases.size(); ++i) {
        if (i < frames.size()) {
            page.addCase(cases[i], frames[i].exact, frames[i].raster, "model");
        } else {
            page.addCase(cases[i]);
        }
    }
}

std::filesystem::path writeReportPage(const compare::HtmlReport& page, const std::filesystem::path& directory) {
    std::error_code error;
    std::filesystem::create_directories(directory, error);
    if (error) throw image::ImageError(directory, "cannot make the report's folder: " + error.message());
    const std::filesystem::path path = directory / "index.html";
    page.write(path);
    return path;
}

void addReportCommand(CLI::App& app, int& exitCode) {
    auto options = std::make_shared<ReportCommandOptions>();
    CLI::App* command = app.add_subcommand(
        "report",
        "Verify each scene in each shading mode (as `verify` does) and write DIR/index.html: one self-contained page "
        "with the frames, heat maps, values under the cursor, artifact regions, figures and gates");
    command->add_option("scenes", options->scenes, "Scene files")->required();
    options->parse.addParseOptionsTo(*command);
    command->add_option("-o,--output", options->output, "The report's folder (DIR/index.html is written)")->required();
    command->add_option("--modes", options->modes, "Shading modes to verify")->delimiter(',')->capture_default_str();
    command->add_flag("--sweep", options->sweep,
                      "Also run the accuracy-vs-time sweep on each scene (tessellation 2, 4, 8, 16, 3 frames each) "
                      "and show its plot");
    command->add_option("--orbit-light", options->orbitFrames,
                        "Also render N frames of each scene with its first light swept across the front, in Gouraud "
                        "and Phong, shown as an animation")
        ->check(CLI::Range(1, 1000));
    command->add_option("--orbit-tessellation", options->orbitTessellation,
                        "Render the orbit with meshes no finer than this level (the verified cases keep the "
                        "scene's): on a coarse mesh Gouraud's highlight vanishes between vertices")
        ->check(CLI::Range(1, scenes::maxTessellationLevel));
    command->add_flag("-q,--quiet", options->quiet, "Print only the closing verdict line and the report's path");
    command->callback([options, &exitCode] {
        VerifySettings settings;
        settings.modes = parseModes(options->modes);
        const scenes::ParseOptions parseOptions = options->parse.parseOptions();
        // Every scene is read before anything is rendered, as in verify.
        std::vector<scenes::Scene> scenes;
        for (const std::string& path : options->scenes) scenes.push_back(scenes::parseSceneFile(path, parseOptions));

        compare::SuiteReport report;
        compare::HtmlReport page("shadecheck report");
        Verifier verifier;
        for (std::size_t s = 0; s < scenes.size(); ++s) {
            std::vector<CaseFrames> frames;
            std::vector<compare::SuiteCase> cases = verifier.verify(scenes[s], settings, &frames);
            addVerifiedCases(page, cases, frames);
            frames.clear();
            for (compare::SuiteCase& c : cases) report.cases.push_back(std::move(c));
            if (options->orbitFrames) {
                addOrbit(page, scenes[s], options->scenes[s], parseOptions, options->orbitTessellation,
                         *options->orbitFrames);
            }
            if (options->sweep) addSweep(page, scenes[s], options->scenes[s], settings.modes, parseOptions);
        }
        const std::filesystem::path written = writeReportPage(page, options->output);
        std::string text = compare::formatSuiteText(report);
        if (options->quiet) text = text.substr(text.rfind('\n', text.size() - 2) + 1);
        std::cout << text << "report: " << written.string() << "\n";
        exitCode = compare::exitCode(report.verdict());
    });
}

}  // namespace shadecheck::cli
