#include "cli/report_command.h"

#include <iostream>
#include <memory>
#include <optional>

#include "cli/exit_codes.h"
#include "cli/progress_bar.h"
#include "cli/scene_options.h"
#include "cli/shader_option.h"
#include "image/output_set.h"
#include "report/suite_report.h"
#include "scenes/tessellation.h"
#include "verify/memory_budget.h"
#include "verify/report_page.h"
#include "verify/scene_reading.h"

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
    ShaderOption shader;
};

}  // namespace

void addReportCommand(CLI::App& app, int& exitCode) {
    auto options = std::make_shared<ReportCommandOptions>();
    CLI::App* command = app.add_subcommand(
        "report",
        "Verify each scene in each shading mode (as `verify` does) and write DIR/index.html: one self-contained page "
        "with the frames, heat maps, values under the cursor, artifact regions, figures and gates");
    command->add_option("scenes", options->scenes, "Scene files (with --shader, default: its shipped set)");
    options->parse.addParseOptionsTo(*command);
    command->add_option("-o,--output", options->output,
                        "The report's folder: DIR/index.html is written, DIR made if missing (its parent must exist)")
        ->required();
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
    options->shader.addTo(*command);
    command->callback([options, command, &exitCode] {
        verify::VerifySettings settings;
        settings.modes = parseModesOption(options->modes);
        const std::optional<raster::UserProgram> shader = options->shader.load(*command, options->quiet);
        if (shader) verify::checkUserProgram(settings, *shader);
        image::OutputSet outputs;  // checked before any scene is read
        outputs.check(verify::reportPagePath(options->output), true);
        const scenes::ParseOptions parseOptions = options->parse.parseOptions();
        const std::vector<verify::SceneInput> inputs = scenesToRun(options->parse, options->scenes, shader, options->quiet);
        options->parse.memory.check(verify::estimateVerify(inputs, settings, {.page = true}, "report"));
        const verify::ReportExtras extras{options->sweep, options->orbitFrames, options->orbitTessellation, parseOptions};

        report::HtmlReport page("shadecheck report");
        std::vector<std::string> notes;
        StagedProgressBar progress;
        const compare::SuiteReport suite = verify::buildReport(
            page, inputs, settings, extras, notes,
            [&progress](std::string_view stage, std::size_t done, std::size_t total) { progress.update(stage, done, total); });
        progress.finish();
        for (const std::string& note : notes) std::cerr << note << "\n";
        const std::filesystem::path written = verify::writeReportPage(page, options->output, outputs);
        outputs.commit();
        std::string text = report::formatSuiteText(suite);
        if (options->quiet) text = text.substr(text.rfind('\n', text.size() - 2) + 1);
        std::cout << text << "report: " << written.string() << "\n";
        exitCode = compare::exitCode(suite.verdict());
    });
}

}  // namespace shadecheck::cli
