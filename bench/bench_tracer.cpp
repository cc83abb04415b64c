// Tracer throughput on a ~1M-triangle sphere at 1024x1024 (issue 4, item 10): raw
// rtcIntersect16 on the tracer's own BVH and camera rays with no shading, beside the
// full shaded frame (every AOV written) without and with shadow rays, in one run.
// Target: the shaded frame at >= 70% of the raw ray rate; and (issue 18) the gouraud
// and flat frames within 1.3x of phong's (BM_VertexModesVersusPhong, shadows off);
// and (issue 18, item 2) the lecture scene's exact teapot against phong
// (BM_LectureExactVersusPhong).
//
//   cmake -S . -B build-release -DCMAKE_BUILD_TYPE=Release && cmake --build build-release --target bench_tracer
//   build-release/bench/bench_tracer
//
// Counters: Mrays/s counts every ray cast (primary + shadow); primary_Mrays/s only
// the primary rays, one per pixel: compare a shaded row's primary_Mrays/s with the raw
// row of the same thread count (threads=N) from the same run. Both use Embree's
// COHERENT packet traversal for primary rays, which tripled the raw rate here; the
// scene has two lights (a directional and a point light), so a phong hit evaluates
// the formula twice, and the shadow variant casts two shadow rays per hit.
// On a shared 2-vCPU VM, time the one-thread rows: the two-thread rows only scale
// when nothing else runs. BM_ShadedVersusRaw measures the target as a ratio of
// frames traced in pairs, which the machine's drift between rows does not move.
#include <algorithm>
#include <atomic>
#include <chrono>
#include <map>
#include <memory>
#include <string>
#include <tuple>
#include <vector>

#include <benchmark/benchmark.h>
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include "image/aov.h"
#include "raytrace/camera_rays.h"
#include "raytrace/embree_device.h"
#include "raytrace/eye_scene.h"
#include "raytrace/fp_mode.h"
#include "raytrace/teapot_surface.h"
#include "raytrace/tracer.h"
#include "scenes/parser.h"

namespace {

using namespace shadecheck;

constexpr int side = 1024;

// tessellation 250: 8 n (2n - 1) = 998,000 triangles. The sphere covers about 55% of
// the frame, so the background rays (cheap misses) do not flatter the rate.
// `lights` are scene lines; `shadows` turns the shadow effect on or off.
scenes::Scene sphereScene(bool shadows) {
    std::string text = "size 1024 1024\ncamera 0 0 2.6  0 0 0  0 1 0  50\ntessellation 250\nmaxdepth 1\n";
    text += shadows ? "shadows on\n" : "shadows off\n";
    text += "directional 0.5 0.6 0.7  0.8 0.8 0.8\npoint 2 2 3  0.5 0.5 0.5\n";
    text += "ambient 0.05 0.05 0.05\ndiffuse 0.6 0.4 0.3\nspecular 0.3 0.3 0.3\nshininess 40\nsphere 0 0 0 1\n";
    return scenes::parseSceneText(text, "bench-sphere", ".");
}

// The tracer's own BVH (same builder, same flags) and camera rays, built once.
struct RawSetup {
    scenes::Scene scene = sphereScene(false);
    raytrace::EmbreeDevice device;
    raytrace::EyeScene bvh{device, scene, false};
    raytrace::CameraRays camera{scene.camera, side, side};
};

RawSetup& rawSetup() {
    static RawSetup setup;
    return setup;
}

// The frame loop's packets (4x4 rays in 256x4-pixel tiles over TBB, as
// raytrace/frame_loop.cpp) with nothing after rtcIntersect16 but a count of hits, so
// the rays cannot be optimized away. Returns the number of hits.
unsigned long long rawFrame(RawSetup& s, tbb::task_arena& arena) {
    constexpr int stripWidth = 256, stripHeight = 4;
    const int stripsX = side / stripWidth, strips = stripsX * (side / stripHeight);
    std::atomic<unsigned long long> hits{0};
    arena.execute([&] {
        tbb::parallel_for(tbb::blocked_range<int>(0, strips), [&](const tbb::blocked_range<int>& range) {
            raytrace::ScopedFlushDenormals flush;
            RTCIntersectContext context;
            rtcInitIntersectContext(&context);
            context.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;  // as the tracer's primary packets
            unsigned long long local = 0;
            for (int strip = range.begin(); strip != range.end(); ++strip) {
                const int x0 = (strip % stripsX) * stripWidth, y0 = (strip / stripsX) * stripHeight;
                for (int px = x0; px < x0 + stripWidth; px += 4) {
                    alignas(64) int valid[16];
                    alignas(64) RTCRayHit16 packet;
                    for (int i = 0; i < 16; ++i) {
                        glm::vec3 d = s.camera.direction(px + i % 4, y0 + i / 4);
                        valid[i] = -1;
                        packet.ray.org_x[i] = packet.ray.org_y[i] = packet.ray.org_z[i] = 0.0f;
                        packet.ray.dir_x[i] = d.x;
                        packet.ray.dir_y[i] = d.y;
                        packet.ray.dir_z[i] = d.z;
                        packet.ray.tnear[i] = s.camera.tnear();
                        packet.ray.tfar[i] = s.camera.tfar();
                        packet.ray.time[i] = 0.0f;
                        packet.ray.mask[i] = 0xFFFFFFFFu;
                        packet.ray.id[i] = static_cast<unsigned>(i);
                        packet.ray.flags[i] = 0;
                        packet.hit.geomID[i] = RTC_INVALID_GEOMETRY_ID;
                        packet.hit.primID[i] = RTC_INVALID_GEOMETRY_ID;
                        packet.hit.instID[0][i] = RTC_INVALID_GEOMETRY_ID;
                    }
                    rtcIntersect16(valid, s.bvh.handle(), &context, &packet);
                    for (int i = 0; i < 16; ++i) local += packet.hit.geomID[i] != RTC_INVALID_GEOMETRY_ID;
                }
            }
            hits += local;
        });
    });
    return hits.load();
}

void BM_RawIntersect16(benchmark::State& state) {
    const int threads = static_cast<int>(state.range(0));
    RawSetup& s = rawSetup();
    tbb::task_arena arena(threads);
    unsigned long long hits = 0;
    for (auto _ : state) hits += rawFrame(s, arena);
    benchmark::DoNotOptimize(hits);
    const double rays = static_cast<double>(side) * side;
    state.counters["Mrays/s"] = benchmark::Counter(rays * 1e-6, benchmark::Counter::kIsIterationInvariantRate);
    state.counters["primary_Mrays/s"] = state.counters["Mrays/s"];
    state.counters["covered"] = static_cast<double>(hits) / static_cast<double>(state.iterations()) / rays;
    state.counters["threads"] = threads;
}

// The full frame: shading of every hit in the given mode, every AOV layer written to
// a reused frame (fresh pages cost ~7 us each here, which would time the allocator).
// Tracers are cached: Google Benchmark calls a benchmark several times while it
// settles on an iteration count, and a 1M-triangle build takes ~0.3 s.
struct Shaded {
    Shaded(raytrace::TraceShading mode, bool shadows, int threads)
        : scene(sphereScene(shadows)), tracer(scene, [&] {
              raytrace::TraceOptions options;
              options.shading = mode;
              options.threads = threads;
              return options;
          }()), frame(image::aov::makeRenderFrame(side, side)) {}
    scenes::Scene scene;
    raytrace::Tracer tracer;
    image::Frame frame;
};

void shaded(benchmark::State& state, raytrace::TraceShading mode, bool shadows) {
    const int threads = static_cast<int>(state.range(0));
    static std::map<std::tuple<raytrace::TraceShading, bool, int>, std::unique_ptr<Shaded>> cache;
    auto& entry = cache[{mode, shadows, threads}];
    if (!entry) entry = std::make_unique<Shaded>(mode, shadows, threads);
    raytrace::TraceStats stats;
    for (auto _ : state) entry->tracer.render(entry->frame, &stats);
    const double primary = static_cast<double>(stats.primaryRays);
    const double all = primary + static_cast<double>(stats.shadowRays + stats.reflectionRays);
    state.counters["Mrays/s"] = benchmark::Counter(all * 1e-6, benchmark::Counter::kIsIterationInvariantRate);
    state.counters["primary_Mrays/s"] = benchmark::Counter(primary * 1e-6, benchmark::Counter::kIsIterationInvariantRate);
    state.counters["shadow_rays_per_frame"] = static_cast<double>(stats.shadowRays);
    state.counters["threads"] = threads;
    state.counters["build_ms"] = entry->tracer.buildMs();
}

// The target itself, measured in pairs: each iteration traces a raw frame and then the
// shaded Phong frame, back to back. This machine's speed drifts by up to 30% over
// seconds, which moves whole benchmark rows against each other; two frames ~0.1 s apart
// see the same machine. shaded_rate_vs_raw is the median over the pairs of
// raw time / shaded time (the shaded frame's ray rate as a fraction of the raw rate);
// the target is >= 0.70.
void BM_ShadedVersusRaw(benchmark::State& state) {
    const int threads = static_cast<int>(state.range(0));
    RawSetup& raw = rawSetup();
    tbb::task_arena arena(threads);
    static std::map<int, std::unique_ptr<Shaded>> cache;
    auto& entry = cache[threads];
    if (!entry) entry = std::make_unique<Shaded>(raytrace::TraceShading::phong, false, threads);
    std::vector<double> rawMs, shadedMs, fractions;
    unsigned long long hits = 0;
    for (auto _ : state) {
        const auto start = std::chrono::steady_clock::now();
        hits += rawFrame(raw, arena);
        const auto middle = std::chrono::steady_clock::now();
        entry->tracer.render(entry->frame, nullptr);
        const auto end = std::chrono::steady_clock::now();
        rawMs.push_back(std::chrono::duration<double, std::milli>(middle - start).count());
        shadedMs.push_back(std::chrono::duration<double, std::milli>(end - middle).count());
        fractions.push_back(rawMs.back() / shadedMs.back());
        state.SetIterationTime(std::chrono::duration<double>(end - start).count());
    }
    benchmark::DoNotOptimize(hits);
    auto median = [](std::vector<double> v) {
        std::sort(v.begin(), v.end());
        return v.empty() ? 0.0 : v[v.size() / 2];
    };
    state.counters["raw_ms"] = median(rawMs);
    state.counters["shaded_ms"] = median(shadedMs);
    state.counters["shaded_rate_vs_raw"] = median(fractions);
    state.counters["threads"] = threads;
}

// Issue 18, item 3: gouraud and flat within 1.3x of phong. Each iteration traces the
// phong, gouraud and flat frames back to back (the drift between rows, as above, would
// move separate rows against each other); gouraud_vs_phong and flat_vs_phong are the
// medians over the iterations of each frame's time over the phong frame's beside it.
void BM_VertexModesVersusPhong(benchmark::State& state) {
    const int threads = static_cast<int>(state.range(0));
    const bool shadows = state.range(1) != 0;
    using raytrace::TraceShading;
    static std::map<std::tuple<TraceShading, bool, int>, std::unique_ptr<Shaded>> cache;
    auto tracer = [&](TraceShading mode) -> Shaded& {
        auto& entry = cache[{mode, shadows, threads}];
        if (!entry) entry = std::make_unique<Shaded>(mode, shadows, threads);
        return *entry;
    };
    Shaded& phong = tracer(TraceShading::phong);
    Shaded& gouraud = tracer(TraceShading::gouraud);
    Shaded& flat = tracer(TraceShading::flat);
    std::vector<double> phongMs, gouraudMs, flatMs, gouraudRatio, flatRatio;
    auto timeFrame = [](Shaded& s) {
        const auto start = std::chrono::steady_clock::now();
        s.tracer.render(s.frame, nullptr);
        return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    };
    for (auto _ : state) {
        phongMs.push_back(timeFrame(phong));
        gouraudMs.push_back(timeFrame(gouraud));
        flatMs.push_back(timeFrame(flat));
        gouraudRatio.push_back(gouraudMs.back() / phongMs.back());
        flatRatio.push_back(flatMs.back() / phongMs.back());
        state.SetIterationTime((phongMs.back() + gouraudMs.back() + flatMs.back()) * 1e-3);
    }
    auto median = [](std::vector<double> v) {
        std::sort(v.begin(), v.end());
        return v.empty() ? 0.0 : v[v.size() / 2];
    };
    state.counters["phong_ms"] = median(phongMs);
    state.counters["gouraud_ms"] = median(gouraudMs);
    state.counters["flat_ms"] = median(flatMs);
    state.counters["gouraud_vs_phong"] = median(gouraudRatio);
    state.counters["flat_vs_phong"] = median(flatRatio);
    state.counters["threads"] = threads;
    state.counters["shadows"] = shadows ? 1 : 0;
}

// Issue 18, item 2: trace exact of the lecture scene (640x480, a level-12 teapot on a
// box) against trace phong. Each iteration builds both tracers, then traces each one's
// frame into a reused frame, back to back (the drift between rows, as above). The build
// of exact intersects a level-32 mesh of the teapot (131,072 triangles, 14x the scene's)
// whose hits are refined onto the Bezier patches. A warm process: the first build of a
// process also pays Embree's start (threads, first pages), which `render --time` shows.
void BM_LectureExactVersusPhong(benchmark::State& state) {
    const int threads = static_cast<int>(state.range(0));
    const scenes::Scene scene = scenes::parseSceneFile(std::string(SHADECHECK_SOURCE_DIR) +
                                                       "/scenes/catalog/lecture/mytest3.scene");
    image::Frame frame = image::aov::makeRenderFrame(scene.width, scene.height);
    std::vector<double> buildMs[2], traceMs[2], buildRatio, traceRatio;
    const raytrace::TraceShading modes[2] = {raytrace::TraceShading::exact, raytrace::TraceShading::phong};
    for (auto _ : state) {
        double total = 0.0;
        for (int m = 0; m < 2; ++m) {
            raytrace::TraceOptions options;
            options.shading = modes[m];
            options.threads = threads;
            const raytrace::Tracer tracer(scene, options);
            raytrace::TraceStats stats;
            tracer.render(frame, &stats);
            buildMs[m].push_back(stats.buildMs);
            traceMs[m].push_back(stats.traceMs);
            total += stats.buildMs + stats.traceMs;
        }
        buildRatio.push_back(buildMs[0].back() / buildMs[1].back());
        traceRatio.push_back(traceMs[0].back() / traceMs[1].back());
        state.SetIterationTime(total * 1e-3);
    }
    auto median = [](std::vector<double> v) {
        std::sort(v.begin(), v.end());
        return v.empty() ? 0.0 : v[v.size() / 2];
    };
    state.counters["exact_build_ms"] = median(buildMs[0]);
    state.counters["phong_build_ms"] = median(buildMs[1]);
    state.counters["exact_trace_ms"] = median(traceMs[0]);
    state.counters["phong_trace_ms"] = median(traceMs[1]);
    state.counters["build_exact_vs_phong"] = median(buildRatio);
    state.counters["trace_exact_vs_phong"] = median(traceRatio);
    state.counters["threads"] = threads;
}

// What every process's first exact build paid before the level-32 bound became a
// constant (raytrace/teapot_surface.h): the plain sampling.
void BM_SampledMeshGap(benchmark::State& state) {
    double gap = 0.0;
    for (auto _ : state) gap += raytrace::sampleNewellMeshGap(raytrace::exactTeapotLevel);
    benchmark::DoNotOptimize(gap);
}

void BM_ShadedPhong(benchmark::State& state) { shaded(state, raytrace::TraceShading::phong, false); }
void BM_ShadedGouraud(benchmark::State& state) { shaded(state, raytrace::TraceShading::gouraud, false); }
void BM_ShadedFlat(benchmark::State& state) { shaded(state, raytrace::TraceShading::flat, false); }
void BM_ShadedPhongShadows(benchmark::State& state) { shaded(state, raytrace::TraceShading::phong, true); }

BENCHMARK(BM_RawIntersect16)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(2.0);
BENCHMARK(BM_ShadedPhong)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(2.0);
BENCHMARK(BM_ShadedGouraud)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(2.0);
BENCHMARK(BM_ShadedFlat)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(2.0);
BENCHMARK(BM_ShadedPhongShadows)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(2.0);
BENCHMARK(BM_ShadedVersusRaw)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseManualTime()->MinTime(4.0);
// {threads, shadows}
BENCHMARK(BM_VertexModesVersusPhong)
    ->Args({1, 0})->Args({2, 0})->Args({2, 1})
    ->Unit(benchmark::kMillisecond)->UseManualTime()->MinTime(4.0);
BENCHMARK(BM_LectureExactVersusPhong)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseManualTime()->MinTime(3.0);
BENCHMARK(BM_SampledMeshGap)->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(1.0);

}  // namespace

BENCHMARK_MAIN();
