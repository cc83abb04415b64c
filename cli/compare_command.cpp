#include "cli/compare_command.h"

#include <iostream>
#include <memory>

#include "cli/exit_codes.h"
#include "cli/memory_option.h"
#include "compare/compare.h"
#include "compare/not_comparable.h"
#include "compare/read_pair.h"
#include "image/image_shape.h"
#include "image/output_set.h"
#include "report/diff_frame.h"
#include "report/heatmap.h"
#include "report/json_report.h"
#include "report/text_report.h"

namespace shadecheck::cli {

namespace {

struct CompareCommandOptions {
    std::string reference;
    std::string test;
    std::vector<std::string> channels;
    std::string json;
    std::string heatmap;
    std::string diff;
    report::HeatmapOptions heatmapOptions;
    compare::Thresholds thresholds;
    compare::DetectorOptions detectors;
    bool statisticsOnly = false;
    MemoryLimitOption memory;
};

}  // namespace

void addCompareCommand(CLI::App& app, int& exitCode) {
    auto options = std::make_shared<CompareCommandOptions>();
    compare::Thresholds& t = options->thresholds;
    compare::DetectorOptions& d = options->detectors;
    CLI::App* command = app.add_subcommand(
        "compare", "Compare a test image with a reference (EXR, PNG or JPEG): idiff's figures, error by cause, artifacts");
    command->add_option("reference", options->reference, "The reference image (believed right)")->required();
    command->add_option("test", options->test, "The image under test")->required();
    command->add_option("--channels", options->channels, "Channels to compare (default: R,G,B of renders, else all in common)")
        ->delimiter(',');
    command->add_option("--fail", t.fail, "A pixel fails when some channel differs by more than this (absolute)")->capture_default_str();
    command->add_option("--failrelative", t.failRelative, "...and by more than this relative error")->capture_default_str();
    command->add_option("--failpercent", t.failPercent, "Fail only when more than this percent of pixels fail")->capture_default_str();
    command->add_option("--hardfail", t.hardFail, "Fail when any difference exceeds this, whatever else allows")->capture_default_str();
    command->add_option("--allowfailures", t.allowFailures, "Failing pixels tolerated (never overrides --hardfail)")->capture_default_str();
    command->add_option("--warn", t.warn, "A pixel warns when some channel differs by more than this")->capture_default_str();
    command->add_option("--warnrelative", t.warnRelative, "...and by more than this relative error")->capture_default_str();
    command->add_option("--warnpercent", t.warnPercent, "Warn only when more than this percent of pixels warn")->capture_default_str();
    command->add_option("--hardwarn", t.hardWarn, "Warn when any difference exceeds this")->capture_default_str();
    command->add_option("--highlight-threshold", d.highlightThreshold, "Specular luminance that makes a highlight (linear)")->capture_default_str();
    command->add_option("--highlight-ratio", d.highlightRatio, "Missed: test below this fraction of the reference's specular")->capture_default_str();
    command->add_option("--facet-step", d.facetStep, "Faceting: extra color step across a primitive boundary (linear)")->capture_default_str();
    command->add_option("--min-region", d.minRegionPixels, "Artifact regions smaller than this many pixels are dropped")->capture_default_str();
    command->add_flag("--statistics-only", options->statisticsOnly, "Skip pixel classes and artifact detectors");
    command->add_option("--json", options->json, "Also write every figure as JSON (schema shadecheck.compare)");
    command->add_option("--heatmap", options->heatmap, "Also write a heat map of max |test-ref| per pixel, artifacts outlined (PNG)");
    command->add_option("--heatmap-min", options->heatmapOptions.minError, "Heat map scale's low end (default: its top / 1e4)");
    command->add_option("--heatmap-max", options->heatmapOptions.maxError, "Heat map scale's top (default: the power of ten above the largest error)");
    command->add_option("--diff", options->diff, "Also write test - reference per channel, error and class as EXR");
    options->memory.addTo(*command);
    command->callback([options, &exitCode] {
        try {
            compare::validate(options->thresholds);
            compare::validate(options->detectors);
            report::validate(options->heatmapOptions);
        } catch (const std::invalid_argument& error) {
            throw CLI::ValidationError(error.what());
        }
        image::OutputSet outputs;  // every path checked before the images are read
        for (const std::string* path : {&options->json, &options->heatmap, &options->diff}) outputs.check(*path);
        // From the headers, before the pixels are read; a file whose header cannot be read
        // is left to readPair, which says why in its own words.
        const auto reference = image::readImageShape(options->reference);
        const auto test = image::readImageShape(options->test);
        if (reference && test) {
            options->memory.check(verify::estimateCompare(options->reference + " vs " + options->test, *reference, *test,
                                                          !options->statisticsOnly, !options->heatmap.empty(),
                                                          !options->diff.empty()));
        }
        compare::FramePair frames = compare::readPair(options->reference, options->test);
        compare::CompareOptions compareOptions;
        compareOptions.channels = options->channels;
        compareOptions.thresholds = options->thresholds;
        compareOptions.detectors = options->detectors;
        compareOptions.explain = !options->statisticsOnly;
        compare::Result result;
        try {
            result = compare::compare(frames.reference, frames.test, compareOptions);
        } catch (const compare::NotComparableError& error) {
            // The library knows only the frames; the message gets the file names here.
            std::cerr << options->reference << " vs " << options->test << ": " << error.what() << "\n";
            exitCode = exitNotComparable;
            return;
        }
        std::cout << report::formatText(result, options->reference, options->test);
        using Path = std::filesystem::path;
        if (!options->json.empty()) {
            auto [referenceInput, testInput] = compare::recordPair(options->reference, options->test, frames);
            const report::CompareRecord record{image::buildProvenance(), std::move(referenceInput), std::move(testInput)};
            outputs.write(options->json, [&](const Path& file) { report::writeJson(result, file, &record); });
        }
        if (!options->heatmap.empty()) {
            outputs.write(options->heatmap, [&](const Path& file) {
                report::writeHeatmap(result, frames.reference, frames.test, file, options->heatmapOptions);
            });
        }
        if (!options->diff.empty()) {
            outputs.write(options->diff, [&](const Path& file) { report::writeDiff(result, frames.reference, frames.test, file); });
        }
        outputs.commit();
        exitCode = compare::exitCode(result.verdict);
    });
}

}  // namespace shadecheck::cli
