#include "cli/mutate_command.h"

#include <iostream>
#include <memory>

#include "cli/exit_codes.h"
#include "cli/progress_bar.h"
#include "cli/scene_options.h"
#include "image/output_set.h"
#include "report/json_report.h"
#include "verify/memory_budget.h"
#include "verify/mutation_matrix.h"
#include "verify/scene_reading.h"
#include "verify/shader_mutation.h"
#include "verify/shader_scenes.h"

namespace shadecheck::cli {

namespace {

struct MutateCommandOptions {
    std::vector<std::string> scenes;
    SceneOptions parse;
    std::vector<std::string> mutants;  // empty: the whole catalog
    std::string json;
    std::string shaderInterface;  // --interface: the shader check's catalog instead
};

}  // namespace

void addMutateCommand(CLI::App& app, int& exitCode) {
    auto options = std::make_shared<MutateCommandOptions>();
    CLI::App* command = app.add_subcommand(
        "mutate",
        "Mutation testing of the gate: plant each catalog shading bug in the rasterizer (the tracer stays the "
        "oracle), run verify's cases on the scenes, print the kill matrix (mutant x scene) and the kill rate over "
        "the live mutants (a mutant that changes no raster frame of a scene is equivalent there); exit 0 when the "
        "unmutated build passes every case and every live mutant is killed by some scene, 4 when a scene could not "
        "be read (the others still run), else 2");
    command->add_option("scenes", options->scenes,
                        "Scene files (with their expect lines); with --interface, default: the shader check's shipped set");
    options->parse.addParseOptionsTo(*command);
    command->add_option("--mutants", options->mutants, "Only these mutants, by name (default: the whole catalog)")
        ->delimiter(',');
    command->add_option("--json", options->json, "Write the kill matrix as JSON (schema shadecheck.mutate)");
    command->add_option("--interface", options->shaderInterface,
                        "Mutation testing of the shader check instead: each student bug of this interface's catalog "
                        "(hw2 or lecture) planted in its reference shader, checked as verify --shader checks yours; "
                        "exit 0 when the reference passes clean and every bug is caught on some scene")
        ->check(CLI::IsMember({"hw2", "lecture"}))
        ->excludes("--mutants")
        ->excludes("--json");
    command->callback([options, &exitCode] {
        if (!options->shaderInterface.empty()) {
            const raster::ShaderInterface shaderInterface = *raster::parseShaderInterface(options->shaderInterface);
            const std::vector<verify::SceneInput> inputs =
                options->scenes.empty() ? verify::readShippedShaderScenes(shaderInterface, options->parse.parseOptions())
                                        : options->parse.readSceneBatch(options->scenes);
            const verify::ShaderKillMatrix matrix = verify::runShaderKillMatrix(shaderInterface, inputs);
            std::cout << verify::formatShaderKillMatrix(matrix);
            exitCode = !matrix.unread.empty() ? exitInputError : matrix.complete() ? exitPass : exitFail;
            return;
        }
        if (options->scenes.empty()) throw CLI::ValidationError("scenes", "give at least one scene file (or --interface)");
        std::vector<const raster::Mutation*> mutants;
        try {
            mutants = verify::selectMutants(options->mutants);
        } catch (const std::invalid_argument& error) {
            throw CLI::ValidationError("--mutants", error.what());
        }
        for (const raster::Mutation* m : mutants) raster::checkEdits(*m);  // a stale mutant fails before any work
        image::OutputSet outputs;
        outputs.check(options->json);
        const std::vector<verify::SceneInput> inputs = options->parse.readSceneBatch(options->scenes);
        options->parse.memory.check(verify::estimateMutate(inputs, verify::VerifySettings{}));

        StagedProgressBar progress;  // on a terminal only (DESIGN.md: long work is quiet in CI)
        const verify::KillMatrix matrix = verify::runKillMatrix(
            inputs, verify::sceneLabels(options->scenes), mutants,
            [&progress](std::string_view stage, std::size_t done, std::size_t total) { progress.update(stage, done, total); });
        progress.finish();

        std::cout << verify::formatKillMatrix(matrix);
        if (!options->json.empty()) outputs.writeText(options->json, report::jsonText(verify::killMatrixJson(matrix, options->parse.size)));
        outputs.commit();
        // A scene not read leaves the matrix incomplete: an input error, as in verify.
        exitCode = matrix.unread() > 0 ? exitInputError : matrix.complete() ? exitPass : exitFail;
    });
}

}  // namespace shadecheck::cli
