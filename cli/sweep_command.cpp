#include "cli/sweep_command.h"

#include <iostream>
#include <memory>

#include "bench/sweep/highlight_law.h"
#include "bench/sweep/sweep.h"
#include "cli/exit_codes.h"
#include "cli/progress_bar.h"
#include "cli/scene_options.h"
#include "image/file_access.h"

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

void writeText(const std::string& text, const std::string& path) {
    image::detail::writeAtomically(path, [&text](std::ofstream& out, const std::filesystem::path&) { out << text; });
}

void runLaw(const SweepCommandOptions& options, int& exitCode) {
    bench::HighlightLawOptions law;
    law.shininess = options.shininess;
    law.levels = options.levels;
    law.positionsPerSide = options.positions;
    law.parse = options.scene.parseOptions();
    std::vector<bench::HighlightLawRow> rows;
    {
        ProgressBar bar("highlight law");
        rows = bench::runHighlightLaw(options.scene.path, law,
                                      [&bar](std::size_t done, std::size_t total) { bar.update(done, total); });
    }
    std::cout << bench::formatLawTable(rows);
    if (!options.csv.empty()) writeText(bench::lawCsv(rows), options.csv);
    if (!options.json.empty()) writeText(bench::lawJsonText(rows, options.scene.path), options.json);
    if (!options.plot.empty()) {
        compare::writeSvgPlot(bench::lawPlotSeries(rows), bench::lawPlotAxes(options.scene.path), options.plot);
    }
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
                        "Print the cheapest setting (raster time) whose error is at most this (linear radiance)");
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
                bench::HighlightLawOptions law;
                law.shininess = options->shininess;
                law.levels = options->levels;
                law.positionsPerSide = options->positions;
                bench::validate(law);
            }
            if (!bench::isSweepMetric(options->metric)) bench::errorOf({}, options->metric);
        } catch (const std::invalid_argument& error) {
            throw CLI::ValidationError(error.what());
        }
        if (!options->shininess.empty()) {
            try {
                runLaw(*options, exitCode);
            } catch (const std::invalid_argument& error) {
                throw CLI::ValidationError(error.what());  // a scene without its one sphere
            }
            return;
        }
        bench::SweepOptions sweepOptions;
        sweepOptions.modes.clear();
        for (const std::string& word : options->modes) {
            auto mode = scenes::parseShadingMode(word);
            if (!mode) throw CLI::ValidationError("--modes", "expected flat, gouraud or phong, got '" + word + "'");
            sweepOptions.modes.push_back(*mode);
        }
        sweepOptions.levels = options->levels;
        sweepOptions.repeat = options->repeat;
        sweepOptions.parse = options->scene.parseOptions();
        try {
            bench::validate(sweepOptions);
        } catch (const std::invalid_argument& error) {
            throw CLI::ValidationError(error.what());
        }
        bench::Sweep sweep;
        {
            ProgressBar bar("sweep");
            sweep = bench::runSweep(options->scene.path, sweepOptions,
                                    [&bar](std::size_t done, std::size_t total) { bar.update(done, total); });
        }
        bench::markParetoFront(sweep, options->metric);
        std::cout << bench::formatTable(sweep, options->metric);
        if (options->targetError) {
            const bench::SweepRow* best = bench::cheapestWithin(sweep, options->metric, *options->targetError);
            if (best) {
                std::cout << "cheapest with " << options->metric << " <= " << *options->targetError << ": "
                          << scenes::toString(best->mode) << " at tessellation " << best->level << " ("
                          << best->triangles << " triangles), raster " << best->rasterMs << " ms, "
                          << options->metric << " " << *bench::errorOf(*best, options->metric) << "\n";
            } else {
                std::cout << "no setting reaches " << options->metric << " <= " << *options->targetError << "\n";
            }
        }
        if (!options->csv.empty()) writeText(bench::toCsv(sweep), options->csv);
        if (!options->json.empty()) writeText(bench::toJsonText(sweep, options->metric), options->json);
        if (!options->plot.empty()) {
            compare::writeSvgPlot(bench::plotSeries(sweep, options->metric), bench::plotAxes(sweep, options->metric),
                                  options->plot);
        }
        exitCode = exitPass;
    });
}

}  // namespace shadecheck::cli
