#include "cli/verify_command.h"

#include <iostream>
#include <memory>
#include <optional>

#include "cli/effects_option.h"
#include "cli/exit_codes.h"
#include "cli/scene_options.h"
#include "cli/shader_option.h"
#include "image/output_set.h"
#include "report/heatmap.h"
#include "report/suite_report.h"
#include "verify/gates.h"
#include "verify/memory_budget.h"
#include "verify/report_page.h"
#include "verify/scene_reading.h"
#include "verify/verify_run.h"

namespace shadecheck::cli {

namespace {

struct VerifyCommandOptions {
    std::vector<std::string> scenes;
    SceneOptions parse;
    std::vector<std::string> modes{"flat", "gouraud", "phong"};
    std::string effects;  // empty: what the rasterizer can show too
    std::vector<std::string> gates;
    std::vector<std::string> warnGates;
    compare::DetectorOptions detectors;
    std::string json;
    std::string junit;
    std::string heatmap;
    std::string diff;
    std::string html;
    std::string junitRoot;  // empty: the working directory
    report::HeatmapOptions heatmapOptions;
    bool quiet = false;
    ShaderOption shader;
};

std::vector<compare::Gate> parseGates(const std::vector<std::string>& texts, compare::Verdict onBreach,
                                      const std::string& option) {
    std::vector<compare::Gate> gates;
    for (const std::string& text : texts) {
        try {
            gates.push_back(verify::parseCommandLineGate(text, onBreach, option));
        } catch (const compare::GateError& error) {
            throw CLI::ValidationError(option, error.what());
        }
    }
    return gates;
}

verify::VerifySettings settingsOf(const VerifyCommandOptions& options) {
    verify::VerifySettings settings;
    settings.modes = parseModesOption(options.modes);
    if (!options.effects.empty()) settings.tracedEffects = parseEffectsList(options.effects);
    settings.gates = parseGates(options.gates, compare::Verdict::fail, "--gate");
    for (compare::Gate& gate : parseGates(options.warnGates, compare::Verdict::warn, "--warn-gate")) {
        settings.gates.push_back(gate);
    }
    try {
        compare::validate(options.detectors);
        report::validate(options.heatmapOptions);
    } catch (const std::invalid_argument& error) {
        throw CLI::ValidationError(error.what());
    }
    settings.detectors = options.detectors;
    return settings;
}

}  // namespace

void addVerifyCommand(CLI::App& app, int& exitCode) {
    auto options = std::make_shared<VerifyCommandOptions>();
    compare::DetectorOptions& d = options->detectors;
    CLI::App* command = app.add_subcommand(
        "verify",
        "Render each scene with both engines in each shading mode; report the implementation error (raster M vs "
        "trace M) and the model error (raster M vs trace exact) by cause; gate them");
    command->add_option("scenes", options->scenes, "Scene files (with --shader, default: its shipped set)");
    options->parse.addParseOptionsTo(*command);
    command->add_option("--modes", options->modes, "Shading modes to verify")->delimiter(',')->capture_default_str();
    command->add_option("--effects", options->effects,
                        "Effects the traced images simulate, of those a scene calls for: all, none, or a list of "
                        "attenuation,shadows,reflection,spot (default: attenuation,spot, what the rasterizer shows)");
    command->add_option("--gate", options->gates,
                        "A gate for every scene and mode, [COMPARISON.]CLASS.METRIC OP VALUE, e.g. interior.max<=1e-4 "
                        "or model.missed_highlight.count==0; breached: fail (exit 2)");
    command->add_option("--warn-gate", options->warnGates, "As --gate, but breached: warn (exit 1)");
    command->add_option("--highlight-threshold", d.highlightThreshold, "Specular luminance that makes a highlight (linear)")->capture_default_str();
    command->add_option("--highlight-ratio", d.highlightRatio, "Missed: test below this fraction of the reference's specular")->capture_default_str();
    command->add_option("--facet-step", d.facetStep, "Faceting: extra color step across a primitive boundary (linear)")->capture_default_str();
    command->add_option("--min-region", d.minRegionPixels, "Artifact regions smaller than this many pixels are dropped")->capture_default_str();
    command->add_option("--json", options->json, "Write every figure, gate and timing as JSON (schema shadecheck.verify)");
    command->add_option("--junit", options->junit,
                        "Write JUnit XML: one test case per scene and mode; a warned case passes, its warnings first "
                        "in its output (README, \"JUnit in CI\")");
    command->add_option("--junit-root", options->junitRoot,
                        "JUnit classnames are the scene paths relative to this folder (default: the working "
                        "directory)")
        ->check(CLI::ExistingDirectory);
    command->add_option("--heatmap", options->heatmap,
                        "Write the model error (raster vs trace exact) as a heat map PNG, artifacts outlined; with "
                        "several scenes or modes, FILE.SCENE.MODE.png each");
    command->add_option("--heatmap-min", options->heatmapOptions.minError, "Heat map scale's low end (default: its top / 1e4)");
    command->add_option("--heatmap-max", options->heatmapOptions.maxError, "Heat map scale's top (default: the power of ten above the largest error)");
    command->add_option("--diff", options->diff,
                        "Write the model error as EXR: test - reference per channel, error and pixel class; named "
                        "as --heatmap");
    command->add_option("--html", options->html,
                        "Write DIR/index.html: every case's frames, heat map, values under the cursor, artifact "
                        "regions and gates on one self-contained page (shadecheck report)");
    command->add_flag("-q,--quiet", options->quiet, "Print only the closing verdict line");
    options->shader.addTo(*command);
    command->callback([options, command, &exitCode] {
        verify::VerifySettings settings = settingsOf(*options);
        const std::optional<raster::UserProgram> shader = options->shader.load(*command, options->quiet);
        if (shader) verify::checkUserProgram(settings, *shader);
        image::OutputSet outputs;  // every path checked before any scene is read
        for (const std::string* path : {&options->json, &options->junit, &options->heatmap, &options->diff}) {
            outputs.check(*path);
        }
        if (!options->html.empty()) outputs.check(verify::reportPagePath(options->html), true);
        const std::vector<verify::SceneInput> inputs = scenesToRun(options->parse, options->scenes, shader, options->quiet);
        options->parse.memory.check(verify::estimateVerify(
            inputs, settings, {!options->heatmap.empty(), !options->diff.empty(), !options->html.empty()}));
        report::HtmlReport page("shadecheck verify");
        const verify::CaseDrawings drawings{options->heatmap, options->diff, options->html.empty() ? nullptr : &page,
                                            options->heatmapOptions};
        const compare::SuiteReport suite = verify::verifyScenes(inputs, settings, drawings, outputs);
        std::string text = report::formatSuiteText(suite);
        if (options->quiet) text = text.substr(text.rfind('\n', text.size() - 2) + 1);
        std::cout << text;
        if (!options->json.empty()) {
            outputs.write(options->json, [&](const std::filesystem::path& file) { report::writeSuiteJson(suite, file); });
        }
        if (!options->junit.empty()) {
            const report::JunitOptions junit{options->junitRoot.empty() ? std::filesystem::current_path()
                                                                        : std::filesystem::path(options->junitRoot)};
            outputs.write(options->junit, [&](const std::filesystem::path& file) { report::writeJunit(suite, file, junit); });
        }
        const std::string pagePath = options->html.empty() ? "" : verify::writeReportPage(page, options->html, outputs).string();
        outputs.commit();
        if (!pagePath.empty()) std::cout << "report: " << pagePath << "\n";
        exitCode = compare::exitCode(suite.verdict());
    });
}

}  // namespace shadecheck::cli
