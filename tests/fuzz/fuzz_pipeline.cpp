// libFuzzer target: any bytes as a scene, clamped to a tiny render, through the whole of
// `verify`: both engines in every mode, the comparisons and the built-in gates, with
// the verify library's own entry points. A SceneError is the documented answer to bad
// input. A crash, a sanitizer report, an exception of another kind, a hang, or a NaN in
// any frame (the parser admits finite numbers only, so a NaN is the engines' own) is a
// bug: the target traps.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "image/frame.h"
#include "raytrace/tracer.h"
#include "scenes/parser.h"
#include "scenes/scene_error.h"
#include "verify/scene_reading.h"
#include "verify/verifier.h"

namespace {

using namespace shadecheck;

// What keeps one input to milliseconds: 16 x 12 pixels, spheres and teapots at level 2,
// at most maxTriangles triangles (a tri mesh as long as the input allows is skipped),
// two lights of each kind (the shader's program is specialised on the counts: this
// bounds how many programs llvmpipe compiles over a run) and three mirror bounces.
constexpr int width = 16;
constexpr int height = 12;
constexpr int tessellation = 2;
constexpr std::size_t maxTriangles = 2000;
constexpr std::size_t maxLightsPerKind = 2;
constexpr int maxDepth = 3;

void keepFewLights(scenes::Scene& scene) {
    std::size_t kept[3] = {0, 0, 0};
    std::erase_if(scene.lights, [&kept](const scenes::Light& light) {
        return ++kept[static_cast<int>(light.type)] > maxLightsPerKind;
    });
}

void trapOnNaN(const image::Frame& frame) {
    for (const std::string& name : frame.channelNames()) {
        for (float v : frame.channel(name)) {
            if (std::isnan(v)) __builtin_trap();
        }
    }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    std::string_view text(reinterpret_cast<const char*>(data), size);
    scenes::ParseOptions options;
    options.width = width;
    options.height = height;
    options.tessellationLevel = tessellation;
    scenes::Scene scene;
    try {
        // `obj` lines resolve against a folder that does not exist: fuzz_obj has the
        // OBJ reader.
        scene = scenes::parseSceneText(text, "fuzz.scene", "/nonexistent-shadecheck-fuzz", options);
        verify::checkExpectations(scene);
    } catch (const scenes::SceneError&) {
        return 0;
    }
    if (scene.triangleCount() > maxTriangles) return 0;
    keepFewLights(scene);
    scene.maxDepth = std::min(scene.maxDepth, maxDepth);

    // One renderer for the run: the GL context and its programs are made once. One mode
    // per input, chosen by its length: a comparison costs milliseconds whatever the size
    // (compare's rank histograms are 512 KiB each, fresh memory under ASan), so one mode
    // instead of three runs three times the inputs.
    static verify::Verifier verifier;
    verify::VerifySettings settings;
    settings.modes = {settings.modes.at(size % settings.modes.size())};
    verifier.verify(scene, settings, [](const compare::SuiteCase&, const verify::CaseFrames& frames) {
        trapOnNaN(frames.raster);
        trapOnNaN(frames.trace);
        trapOnNaN(frames.exact);
    });
    // The frame of the effects comparison, with every effect the scene calls for: verify
    // keeps only its findings, so it is traced again here to be looked at.
    if (scene.effects != scene.effects.restrictedTo(settings.tracedEffects)) {
        raytrace::TraceOptions all;
        all.shading = raytrace::TraceShading::exact;
        trapOnNaN(raytrace::trace(scene, all));
    }
    return 0;
}
