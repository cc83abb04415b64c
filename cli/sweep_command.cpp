#include "cli/sweep_command.h"

#include <iostream>
#include <memory>

#include "cli/exit_codes.h"
#include "cli/progress_bar.h"
#include "cli/scene_options.h"
#include "image/output_set.h"
#include "verify/highlight_law.h"
#include "verify/sweep.h"

namespace shadecheck::cli {

namespace {

struct SweepCommandOptions {
    SceneOptions scene;
    std::vector<std::string> modes{"flat", "gouraud", "phong"};
    std::vector<int> levels{2, 4, 8, 16, 32};
    int repeat = 5;
    std::string metric = "overall.rms";
    std::optional<double> targetError;
    std::vector<double> shininess;
    int positions = 3;
    std::string csv;
    std::string json;
    std::string plot;
};

using Path = std::filesystem::path;

void runLaw(const SweepCommandOptions& options, image::OutputSet& outputs, int& exitCode) {
    verify::HighlightLawOptions law;
    law.shininess = options.shininess;
    law.levels = options.levels;
    law.positionsPerSide = options.positions;
    law.parse = options.scene.parseOptions();
    law.checkMemory = [&options](const verify::MemoryEstimate& e) { options.scene.memory.check(e); };
    std::vector<verify::HighlightLawRow> rows;
    {
        ProgressBar bar("highlight law");
        rows = verify::runHighlightLaw(options.scene.path, law,
                                      [&bar](std::size_t done, std::size_t total) { bar.update(done, total); });
    }
    std::cout << verify::formatLawTable(rows);
    if (!options.csv.empty()) outputs.writeText(options.csv, verify::lawCsv(rows));
    if (!options.json.empty()) outputs.writeText(options.json, verify::lawJsonText(rows, options.scene.path));
    if (!options.plot.empty()) {
        outputs.write(options.plot, [&](const Path& file) {
            report::writeSvgPlot(verify::lawPlotSeries(rows), verify::lawPlotAxes(options.scene.path), file);
        });
    }
    outputs.commit();
    exitCode = exitPass;
}

}  // namespace

void addSweepCommand(CLI::App& app, int& exitCode) {
    auto options = std::make_shared<SweepCommandOptions>();
    CLI::App* command = app.add_subcommand(
        "sweep", "Time each shading mode at each tessellation level in both engines and measure its error against the "
                 "true surface; with --shininess, measure how often Gouraud misses highlights on a sphere");
    command->add_option("scene", options->scene.path, "Scene file")->required();
    options->scene.addParseOptionsTo(*command, false);
    command->add_option("--modes", options->modes, "Shading modes")->delimiter(',')->capture_default_str();
    command->add_option("--tessellation", options->levels, "Tessellation levels")->delimiter(',')->capture_default_str();
    command->add_option("--repeat", options->repeat, "Warm frames timed per engine and row (the median is reported)")
        ->capture_default_str();
    command->add_option("--metric", options->metric,
                        "Error for the plot, the Pareto front and --target-error: interior|overall . rms|max|p99")
        ->capture_default_str();
    command->add_option("--target-error", options->targetError,
                        "Print the cheapest setting (raster time) whose error is at most this (linear radiance); "
                        "exit 1 when no setting reaches it");
    command->add_option("--shininess", options->shininess,
                        "Run the highlight law instead: these shininess values on the scene's one sphere")
        ->delimiter(',');
    command->add_option("--positions", options->positions,
                        "Highlight law: highlight positions per side of a mesh cell (their square per row)")
        ->capture_default_str();
    command->add_option("--csv", options->csv, "Write the rows as CSV");
    command->add_option("--json", options->json, "Write the rows as JSON");
    command->add_option("--plot", options->plot, "Write the plot as SVG");
    command->callback([options, &exitCode] {
        try {
            if (!options->shininess.empty()) {
                verify::HighlightLawOptions law;
                law.shininess = options->shininess;
                law.levels = options->levels;
                law.positionsPerSide = options->positions;
                verify::validate(law);
            }
            if (!verify::isSweepMetric(options->metric)) verify::errorOf({}, options->metric);
        } catch (const std::invalid_argument& error) {
            throw CLI::ValidationError(error.what());
        }
        image::OutputSet outputs;  // every path checked before any frame is rendered
        for (const std::string* path : {&options->csv, &options->json, &options->plot}) outputs.check(*path);
        if (!options->shininess.empty()) {
            try {
                runLaw(*options, outputs, exitCode);
            } catch (const std::invalid_argument& error) {
                throw CLI::ValidationError(error.what());  // a scene without its one sphere
            }
            return;
        }
        verify::SweepOptions sweepOptions;
        sweepOptions.modes = parseModesOption(options->modes);
        sweepOptions.levels = options->levels;
        sweepOptions.repeat = options->repeat;
        sweepOptions.parse = options->scene.parseOptions();
        sweepOptions.checkMemory = [&options](const verify::MemoryEstimate& e) { options->scene.memory.check(e); };
        try {
            verify::validate(sweepOptions);
        } catch (const std::invalid_argument& error) {
            throw CLI::ValidationError(error.what());
        }
        verify::Sweep sweep;
        {
            ProgressBar bar("sweep");
            sweep = verify::runSweep(options->scene.path, sweepOptions,
                                    [&bar](std::size_t done, std::size_t total) { bar.update(done, total); });
        }
        verify::markParetoFront(sweep, options->metric);
        std::cout << verify::formatTable(sweep, options->metric);
        const verify::SweepRow* best =
            options->targetError ? verify::cheapestWithin(sweep, options->metric, *options->targetError) : nullptr;
        if (options->targetError) {
            if (best) {
                std::cout << "cheapest with " << options->metric << " <= " << *options->targetError << ": "
                          << scenes::toString(best->mode)
                          << (sweep.tessellationApplies ? " at tessellation " + std::to_string(best->level) : "")
                          << " (" << best->triangles << " triangles), raster " << best->rasterMs << " ms, "
                          << options->metric << " " << *verify::errorOf(*best, options->metric) << "\n";
            } else {
                std::cout << "no setting reaches " << options->metric << " <= " << *options->targetError << "\n";
            }
        }
        if (!options->csv.empty()) outputs.writeText(options->csv, verify::toCsv(sweep));
        if (!options->json.empty()) outputs.writeText(options->json, verify::toJsonText(sweep, options->metric));
        if (!options->plot.empty()) {
            outputs.write(options->plot, [&](const Path& file) {
                report::writeSvgPlot(verify::plotSeries(sweep, options->metric), verify::plotAxes(sweep, options->metric),
                                     file);
            });
        }
        outputs.commit();
        // A target nothing reaches is the warning of an idiff-style gate: exit 1.
        exitCode = options->targetError && !best ? exitWarn : exitPass;
    });
}

}  // namespace shadecheck::cli
