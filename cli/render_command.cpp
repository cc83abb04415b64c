#include "cli/render_command.h"

#include <iostream>
#include <memory>
#include <optional>

#include "cli/effects_option.h"
#include "cli/exit_codes.h"
#include "cli/scene_options.h"
#include "image/aov.h"
#include "image/exr_io.h"
#include "image/output_set.h"
#include "image/png_io.h"
#include "raster/raster_renderer.h"
#include "raytrace/tracer.h"
#include "scenes/parser.h"
#include "verify/provenance.h"
#include "verify/memory_budget.h"
#include "verify/scene_reading.h"

namespace shadecheck::cli {

namespace {

struct RenderOptions {
    SceneOptions scene;
    std::string engine = "raster";
    std::string shading;  // empty: the scene's `shading` line
    std::string output;
    std::string png;
    std::string effects = "all";
    std::string compression = "zip";
    bool time = false;
};

// What render writes its frame to: a .png name is the 8-bit color, a .exr name the
// float layers; a scene's `output` of another kind (the course writes scene1.ppm or
// .jpg) becomes an EXR of that name with .exr: float layers are what the tools read.
struct RenderTarget {
    std::string file;
    bool png = false;
};

// fromScene: the name is the scene's `output`; else it is -o's, which must be .exr or .png.
RenderTarget targetOf(const std::string& name, bool fromScene) {
    const std::filesystem::path path(name);
    if (path.extension() == ".png") return {name, true};
    if (path.extension() == ".exr") return {name, false};
    if (!fromScene) throw CLI::ValidationError("--output", "expected a .exr or .png file name, got '" + name + "'");
    return {std::filesystem::path(name).replace_extension(".exr").string(), false};
}

image::Frame renderRaster(const scenes::Scene& scene, const RenderOptions& options) {
    scenes::ShadingMode mode = scene.shading;
    if (!options.shading.empty()) {
        auto parsed = scenes::parseShadingMode(options.shading);
        if (!parsed) throw CLI::ValidationError("--shading", "the raster engine renders flat, gouraud or phong, not '" + options.shading + "'");
        mode = *parsed;
    }
    raster::RasterRenderer renderer;
    raster::RasterTimings timings;
    image::Frame frame = renderer.render(scene, mode, &timings);
    image::addToMetadata(verify::rasterFrameProvenance(renderer, scene, mode), frame.metadata());
    if (options.time) {
        std::cout << "raster " << scenes::toString(mode) << " " << scene.width << "x" << scene.height << ", "
                  << scene.triangleCount() << " triangles: setup " << timings.setupMs << " ms, upload "
                  << timings.uploadMs << " ms, draw " << timings.drawMs << " ms, readback " << timings.readbackMs
                  << " ms\n";
    }
    return frame;
}

image::Frame renderTrace(const scenes::Scene& scene, const RenderOptions& options) {
    raytrace::TraceOptions traceOptions;
    traceOptions.shading = *raytrace::parseTraceShading(scenes::toString(scene.shading));
    if (!options.shading.empty()) {
        auto parsed = raytrace::parseTraceShading(options.shading);
        if (!parsed) throw CLI::ValidationError("--shading", "expected flat, gouraud, phong or exact, got '" + options.shading + "'");
        traceOptions.shading = *parsed;
    }
    traceOptions.allowedEffects = parseEffectsList(options.effects);
    raytrace::TraceStats stats;
    image::Frame frame = raytrace::trace(scene, traceOptions, &stats);
    image::addToMetadata(verify::traceFrameProvenance(scene, traceOptions), frame.metadata());
    if (options.time) {
        std::cout << "trace " << raytrace::toString(traceOptions.shading) << " " << scene.width << "x" << scene.height
                  << ", " << scene.triangleCount() << " triangles: build " << stats.buildMs << " ms, trace "
                  << stats.traceMs << " ms; effects " << scenes::toString(stats.simulated) << "; rays: primary "
                  << stats.primaryRays << ", shadow " << stats.shadowRays << ", reflection " << stats.reflectionRays
                  << "\n";
    }
    return frame;
}

}  // namespace

void addRenderCommand(CLI::App& app, int& exitCode) {
    auto options = std::make_shared<RenderOptions>();
    CLI::App* command = app.add_subcommand("render", "Render one frame of a scene to a multi-layer EXR");
    options->scene.addTo(*command);
    command->add_option("--engine", options->engine, "raster (OpenGL) or trace (Embree)")
        ->check(CLI::IsMember({"raster", "trace"}))
        ->capture_default_str();
    command->add_option("--shading", options->shading,
                        "flat, gouraud or phong (both engines), exact (trace only); default: the scene's");
    command->add_option("-o,--output", options->output,
                        "Output: a .exr (float channels R G B A and AOV layers) or a .png (8-bit color); default: the "
                        "scene's `output` line (a .png name writes the PNG, any other an EXR of that name with .exr)");
    command->add_option("--png", options->png, "Also write the color as an 8-bit PNG");
    command->add_option("--effects", options->effects,
                        "trace: effects to simulate, of those the scene calls for: all, none, or a list of "
                        "attenuation,shadows,reflection,spot")
        ->capture_default_str();
    command->add_option("--compression", options->compression, "EXR compression (lossless)")
        ->check(CLI::IsMember({"zip", "none"}))
        ->capture_default_str();
    command->add_flag("--time", options->time, "Print the time of each stage");
    command->callback([options, &exitCode] {
        bool raster = options->engine == "raster";
        if (raster && options->effects != "all") {
            throw CLI::ValidationError("--effects", "applies to --engine trace; the rasterizer simulates attenuation and spot lights only");
        }
        image::OutputSet outputs;  // every path checked before anything is rendered
        outputs.check(options->png);
        const bool fromScene = options->output.empty();
        RenderTarget target;
        if (!fromScene) {
            target = targetOf(options->output, false);
            outputs.check(target.file);
        }
        scenes::Scene scene = verify::readScene(options->scene.path, options->scene.parseOptions());
        if (fromScene) {
            if (scene.outputName.empty()) {
                throw CLI::ValidationError("--output", "not given, and " + options->scene.path +
                                                           " has no `output` line to take the name from");
            }
            target = targetOf(scene.outputName, true);
            outputs.check(target.file);
        }
        options->scene.memory.check(verify::estimateRender(scene, raster, target.png || !options->png.empty()));
        image::Frame frame = raster ? renderRaster(scene, *options) : renderTrace(scene, *options);
        frame.metadata()[std::string(image::aov::sceneKey)] = scene.sourceName;
        const auto compression = options->compression == "none" ? image::ExrCompression::none : image::ExrCompression::zip;
        outputs.write(target.file, [&](const std::filesystem::path& file) {
            if (target.png) {
                image::writePng(frame, file);
            } else {
                image::writeExr(frame, file, compression);
            }
        });
        if (!options->png.empty()) {
            outputs.write(options->png, [&](const std::filesystem::path& file) { image::writePng(frame, file); });
        }
        outputs.commit();
        if (fromScene) std::cout << "wrote " << target.file << " (the scene's `output` " << scene.outputName << ")\n";
        exitCode = exitPass;
    });
}

}  // namespace shadecheck::cli
