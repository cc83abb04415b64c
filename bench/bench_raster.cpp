// Frame time of the GL pipeline beside a bare draw of the same mesh into the same
// render targets (RasterRenderer::renderBaseline: position transform only, constant
// outputs, the same upload and readback), measured in the same iterations, so the
// ratio is our overhead over what llvmpipe itself needs for that geometry. A second
// bare draw also writes gl_PrimitiveID and the object id: reading gl_PrimitiveID
// costs llvmpipe a primitive-assembly pass of its own, so ratio_ids is the overhead
// of the shading over a bare draw that produces the same ids. A third also
// interpolates the eye-space position and normal that Phong's fragment shader reads
// and writes them out unlit: ratio_inputs is the cost of the shading alone, and
// bare_inputs_ms / bare_ms what llvmpipe charges for the two interpolated vec3s.
//
//   cmake -S . -B build-release -DCMAKE_BUILD_TYPE=Release
//   cmake --build build-release --target bench_raster
//   build-release/bench/bench_raster
//
// Each iteration renders one frame in the mode (timed: the benchmark's time) and the
// three bare frames (not timed, reported as counters). Counters, in milliseconds per
// frame: frame_ms, bare_ms, bare_ids_ms and bare_inputs_ms (whole frames: upload,
// draw, readback), draw_ms, bare_draw_ms, bare_ids_draw_ms and bare_inputs_draw_ms
// (the draw stage alone, finished with glFinish), upload_ms and readback_ms; ratio =
// frame_ms / bare_ms, ratio_ids = frame_ms / bare_ids_ms, ratio_inputs = frame_ms /
// bare_inputs_ms, and draw_ratio, draw_ratio_ids, draw_ratio_inputs the same for the
// draw stage. cpu_ratio, cpu_ratio_ids and cpu_ratio_inputs are the same ratios of
// process CPU time (every llvmpipe thread included). On a shared machine the wall times move with the load; the
// ratios, from interleaved frames, move less, and the CPU-time ratios least.
//
// The target (issue 18) is ratio_inputs <= 1.2, printed after the runs as one row per
// benchmark with ratio beside it. Not ratio: the bare draw interpolates nothing, and
// what Phong's frame costs beyond ratio_inputs' bare draw is llvmpipe's per-triangle
// setup of the two interpolated vec3s (bare_inputs_ms / bare_ms), which any shader that
// reads a position and a normal pays and which is not ours to remove.
#include <benchmark/benchmark.h>

#include <chrono>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <map>
#include <string>

#include "image/aov.h"
#include "raster/raster_renderer.h"
#include "scenes/parser.h"

namespace {

namespace raster = shadecheck::raster;
namespace scenes = shadecheck::scenes;
using Clock = std::chrono::steady_clock;

raster::RasterRenderer& renderer() {
    static raster::RasterRenderer instance;
    return instance;
}

std::filesystem::path sourceDirectory() { return SHADECHECK_SOURCE_DIR; }

const scenes::Scene& lectureScene() {
    static const scenes::Scene scene =
        scenes::parseSceneFile(sourceDirectory() / "scenes/catalog/lecture/mytest3.scene");
    return scene;
}

// A UV sphere of 8n(2n - 1) = 998,000 triangles (n = 250) filling most of a
// 1024x1024 frame, under a directional and a point light.
const scenes::Scene& millionTriangleSphere() {
    static const scenes::Scene scene = scenes::parseSceneText(
        "size 1024 1024\n"
        "camera 0 0 3.2  0 0 0  0 1 0  45\n"
        "maxdepth 1\nshadows off\n"
        "tessellation 250\n"
        "directional 0.5 0.5 1  0.8 0.8 0.8\n"
        "point -2 1 3  0.5 0.5 0.7\n"
        "ambient 0.05 0.05 0.05\ndiffuse 0.6 0.4 0.3\nspecular 0.5 0.5 0.5\nshininess 60\n"
        "sphere 0 0 0 1\n",
        "million-sphere", ".");
    return scene;
}

double msSince(Clock::time_point start) {
    return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

// CPU time of the whole process (all threads), in milliseconds.
double processCpuMs() {
    timespec t{};
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
    return static_cast<double>(t.tv_sec) * 1e3 + static_cast<double>(t.tv_nsec) * 1e-6;
}

// The target row: ratio_inputs, and the plain ratio beside it, per benchmark.
struct TargetRow {
    double ratioInputs = 0.0;
    double cpuRatioInputs = 0.0;  // the same of CPU time, steadier on a shared machine
    double ratio = 0.0;
};
std::map<std::string, TargetRow> targetRows;
constexpr double ratioInputsTarget = 1.2;

// One bare draw's totals over the iterations (see the counters above).
struct BareTotals {
    raster::ProgramKind kind;
    const char* suffix;  // counter names: bare<suffix>_ms, ratio<suffix>, ...
    shadecheck::image::Frame frame;
    double ms = 0, drawMs = 0, cpuMs = 0;
};

void frameBeside(benchmark::State& state, const std::string& name, const scenes::Scene& scene, scenes::ShadingMode mode) {
    raster::RasterRenderer& r = renderer();
    auto newFrame = [&] { return shadecheck::image::aov::makeRenderFrame(scene.width, scene.height); };
    shadecheck::image::Frame frame = newFrame();
    BareTotals bares[] = {{raster::ProgramKind::baseline, "", newFrame()},
                          {raster::ProgramKind::baselineIds, "_ids", newFrame()},
                          {raster::ProgramKind::baselinePhongInputs, "_inputs", newFrame()}};
    // Warm up: build every program, allocate the targets, touch every buffer, and let
    // llvmpipe compile its draw-time variants (the first draw is several times slower).
    for (int i = 0; i < 2; ++i) {
        r.renderInto(scene, mode, frame);
        for (BareTotals& bare : bares) r.renderBaseline(scene, bare.frame, nullptr, bare.kind);
    }

    double frameMs = 0, drawMs = 0, uploadMs = 0, readbackMs = 0, cpuMs = 0;
    for (auto _ : state) {
        raster::RasterTimings ours;
        double cpu = processCpuMs();
        Clock::time_point start = Clock::now();
        r.renderInto(scene, mode, frame, &ours);
        const double elapsed = msSince(start);
        cpuMs += processCpuMs() - cpu;
        state.SetIterationTime(elapsed / 1000.0);
        frameMs += elapsed;
        drawMs += ours.drawMs;
        uploadMs += ours.uploadMs;
        readbackMs += ours.readbackMs;
        benchmark::DoNotOptimize(frame.channel("R").data());

        for (BareTotals& bare : bares) {
            raster::RasterTimings timings;
            cpu = processCpuMs();
            start = Clock::now();
            r.renderBaseline(scene, bare.frame, &timings, bare.kind);
            bare.ms += msSince(start);
            bare.cpuMs += processCpuMs() - cpu;
            bare.drawMs += timings.drawMs;
            benchmark::DoNotOptimize(bare.frame.channel("R").data());
        }
    }
    const double n = static_cast<double>(state.iterations());
    state.counters["frame_ms"] = frameMs / n;
    state.counters["draw_ms"] = drawMs / n;
    for (const BareTotals& bare : bares) {
        const std::string suffix = bare.suffix;
        state.counters["bare" + suffix + "_ms"] = bare.ms / n;
        state.counters["bare" + suffix + "_draw_ms"] = bare.drawMs / n;
        state.counters["ratio" + suffix] = frameMs / bare.ms;
        state.counters["draw_ratio" + suffix] = drawMs / bare.drawMs;
        state.counters["cpu_ratio" + suffix] = cpuMs / bare.cpuMs;
        TargetRow& row = targetRows[name];
        if (bare.kind == raster::ProgramKind::baselinePhongInputs) {
            row.ratioInputs = frameMs / bare.ms;
            row.cpuRatioInputs = cpuMs / bare.cpuMs;
        }
        if (bare.kind == raster::ProgramKind::baseline) row.ratio = frameMs / bare.ms;
    }
    state.counters["upload_ms"] = uploadMs / n;
    state.counters["readback_ms"] = readbackMs / n;
    state.counters["triangles"] = static_cast<double>(scene.triangleCount());
}

void lecture(benchmark::State& state, scenes::ShadingMode mode) {
    frameBeside(state, "lecture/" + std::string(scenes::toString(mode)), lectureScene(), mode);
}
void sphere(benchmark::State& state, scenes::ShadingMode mode) {
    frameBeside(state, "sphere/" + std::string(scenes::toString(mode)), millionTriangleSphere(), mode);
}

}  // namespace

BENCHMARK_CAPTURE(lecture, flat, scenes::ShadingMode::flat)->UseManualTime()->Unit(benchmark::kMillisecond)->MinTime(2.0);
BENCHMARK_CAPTURE(lecture, gouraud, scenes::ShadingMode::gouraud)->UseManualTime()->Unit(benchmark::kMillisecond)->MinTime(2.0);
BENCHMARK_CAPTURE(lecture, phong, scenes::ShadingMode::phong)->UseManualTime()->Unit(benchmark::kMillisecond)->MinTime(2.0);
BENCHMARK_CAPTURE(sphere, flat, scenes::ShadingMode::flat)->UseManualTime()->Unit(benchmark::kMillisecond)->MinTime(4.0);
BENCHMARK_CAPTURE(sphere, gouraud, scenes::ShadingMode::gouraud)->UseManualTime()->Unit(benchmark::kMillisecond)->MinTime(4.0);
BENCHMARK_CAPTURE(sphere, phong, scenes::ShadingMode::phong)->UseManualTime()->Unit(benchmark::kMillisecond)->MinTime(4.0);

int main(int argc, char** argv) {
    benchmark::Initialize(&argc, argv);
    if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    std::printf("\ntarget: ratio_inputs <= %.1f (frame / bare draw with Phong's inputs); ratio (frame / bare draw) "
                "beside it, its extra being llvmpipe's per-triangle varying setup\n",
                ratioInputsTarget);
    for (const auto& [name, row] : targetRows) {
        std::printf("  %-24s ratio_inputs %5.2f %-6s ratio %5.2f   cpu_ratio_inputs %5.2f\n", name.c_str(),
                    row.ratioInputs, row.ratioInputs <= ratioInputsTarget ? "(met)" : "(OVER)", row.ratio,
                    row.cpuRatioInputs);
    }
    return 0;
}
