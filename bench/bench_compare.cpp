// Issue 5 item 9: a statistics-only `compare` of a 3840x2160 float RGB EXR pair, file
// reading included, against `oiiotool --diff` on the same pair, side by side in one run.
// Target: at least 3x faster than oiiotool, with equal figures (checked after the runs:
// the program exits 1 if oiiotool prints other figures than ours).
//
// Run (Release build):  build/bench/bench_compare
// Arguments 0 and 1 of each benchmark are the ZIP and NONE pairs.
// The pair is written once per compression (ZIP, our references' default, and NONE) to a
// temporary folder and removed at exit. oiiotool runs as a subprocess (std::system) timed
// with a steady clock, so its time includes its process start (a few ms), as a CI gate
// running it would pay.
#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <future>
#include <map>
#include <tuple>
#include <regex>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <benchmark/benchmark.h>
#include <unistd.h>

#include "compare/compare.h"
#include "compare/error_stats.h"
#include "compare/pixel_classes.h"
#include "compare/read_pair.h"
#include "report/text_report.h"
#include "image/aov.h"
#include "image/exr_io.h"
#include "image/png_io.h"
#include "raster/raster_renderer.h"
#include "raytrace/tracer.h"
#include "scenes/parser.h"
#include "shading/precision_budget.h"

namespace {

namespace fs = std::filesystem;
using namespace shadecheck;
using Clock = std::chrono::steady_clock;

constexpr int width = 3840;
constexpr int height = 2160;

fs::path folder() {
    static const fs::path dir =
        fs::temp_directory_path() / ("shadecheck-bench-compare-" + std::to_string(::getpid()));
    return dir;
}

const char* compressionName(image::ExrCompression c) {
    return c == image::ExrCompression::zip ? "zip" : "none";
}

struct PairFiles {
    fs::path reference;
    fs::path test;
};

// A smooth reference and a test that differs by noise of +-5e-4 everywhere and by 0.05 on
// one value in 4099: a renderer's small drift plus a few real errors. Deterministic.
PairFiles pairFiles(image::ExrCompression compression) {
    static std::map<image::ExrCompression, PairFiles> written;
    auto found = written.find(compression);
    if (found != written.end()) return found->second;
    image::Frame ref(width, height);
    image::Frame test(width, height);
    unsigned state = 1;
    for (int c = 0; c < 3; ++c) {
        std::string name(1, "RGB"[c]);
        std::span<float> a = ref.addChannel(name);
        std::span<float> b = test.addChannel(name);
        for (int y = 0; y < height; ++y) {
            for (int x = 0; x < width; ++x) {
                std::size_t i = static_cast<std::size_t>(y) * width + x;
                a[i] = 0.5f + 0.5f * std::sin(0.01f * static_cast<float>(x * (c + 1)) +
                                              0.013f * static_cast<float>(y));
                state = state * 1664525u + 1013904223u;
                float noise = (static_cast<float>(state >> 8) / 16777216.0f - 0.5f) * 1e-3f;
                b[i] = a[i] + noise + (state % 4099 == 0 ? 0.05f : 0.0f);
            }
        }
    }
    fs::create_directories(folder());
    PairFiles files{folder() / (std::string("ref-") + compressionName(compression) + ".exr"),
                    folder() / (std::string("test-") + compressionName(compression) + ".exr")};
    image::writeExr(ref, files.reference, compression);
    image::writeExr(test, files.test, compression);
    written[compression] = files;
    return files;
}

// Seconds per iteration of each benchmark's last run, and the last outputs, for the summary.
std::map<std::string, std::vector<double>> seconds;
std::map<image::ExrCompression, compare::Result> ourResult;
std::map<image::ExrCompression, std::string> oiiotoolOutput;

image::ExrCompression compressionOf(const benchmark::State& state) {
    return state.range(0) == 0 ? image::ExrCompression::zip : image::ExrCompression::none;
}

double median(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return v.empty() ? 0.0 : v[v.size() / 2];
}

compare::CompareOptions statisticsOnly() {
    compare::CompareOptions o;
    o.explain = false;
    return o;
}

// What `shadecheck compare REF TEST` does: read both (concurrently), compare, format.
compare::Result shadecheckCompare(const PairFiles& files) {
    compare::FramePair pair = compare::readPair(files.reference, files.test);
    compare::Result result = compare::compare(pair.reference, pair.test, statisticsOnly());
    std::string text = report::formatText(result, files.reference.string(), files.test.string());
    benchmark::DoNotOptimize(text.data());
    return result;
}

// oiiotool --diff on the same pair as a subprocess; returns its output.
std::string oiiotoolDiff(const PairFiles& files, benchmark::State& state) {
    fs::path out = folder() / "oiiotool.txt";
    std::string command = "oiiotool '" + files.reference.string() + "' '" + files.test.string() +
                          "' --diff > '" + out.string() + "' 2>&1";
    int status = std::system(command.c_str());
    std::ifstream in(out);
    std::stringstream text;
    text << in.rdbuf();
    if (text.str().find("Mean error") == std::string::npos) {
        state.SkipWithError(("oiiotool did not run (status " + std::to_string(status) + "): " +
                             text.str()).c_str());
    }
    return text.str();
}

double secondsSince(Clock::time_point start) {
    return std::chrono::duration<double>(Clock::now() - start).count();
}

// Side by side: each iteration runs shadecheck, then oiiotool, on the same files, so that
// both see the same machine load (these VMs share their cores). The reported time is
// shadecheck's; the counters give both medians and their ratio.
void BM_SideBySide(benchmark::State& state) {
    image::ExrCompression compression = compressionOf(state);
    PairFiles files = pairFiles(compression);
    std::vector<double>& ours = seconds[std::string("shadecheck ") + compressionName(compression)];
    std::vector<double>& theirs = seconds[std::string("oiiotool ") + compressionName(compression)];
    ours.clear();
    theirs.clear();
    for (auto _ : state) {
        Clock::time_point start = Clock::now();
        compare::Result result = shadecheckCompare(files);
        ours.push_back(secondsSince(start));
        state.SetIterationTime(ours.back());
        ourResult.insert_or_assign(compression, std::move(result));

        start = Clock::now();
        oiiotoolOutput[compression] = oiiotoolDiff(files, state);
        theirs.push_back(secondsSince(start));
    }
    state.counters["shadecheck_ms"] = median(ours) * 1e3;
    state.counters["oiiotool_ms"] = median(theirs) * 1e3;
    state.counters["speedup"] = median(theirs) / median(ours);
}

// The same compare reading the files one after the other: what the concurrent read gives.
void BM_ShadecheckCompareSerialRead(benchmark::State& state) {
    PairFiles files = pairFiles(compressionOf(state));
    for (auto _ : state) {
        image::Frame ref = image::readImage(files.reference);
        image::Frame test = image::readImage(files.test);
        compare::Result result = compare::compare(ref, test, statisticsOnly());
        benchmark::DoNotOptimize(result.overall.mean);
    }
}

// The statistics alone, frames already in memory.
void BM_StatisticsInMemory(benchmark::State& state) {
    PairFiles files = pairFiles(image::ExrCompression::zip);
    compare::FramePair pair = compare::readPair(files.reference, files.test);
    for (auto _ : state) {
        compare::Result result = compare::compare(pair.reference, pair.test, statisticsOnly());
        benchmark::DoNotOptimize(result.overall.mean);
    }
}

// Issue 18 item 1: compare as verify runs it, on rendered frames with every layer (ids,
// depth, normals, the shading terms), pixel classes and detectors included. The lecture
// scene is rendered once (raster in the mode, trace in the mode, trace exact) and each
// iteration makes verify's two comparisons of one case: implementation (trace mode
// against raster) and model (trace exact against raster), with verify's options.
// Target: at most 10 ms for the pair at 640x480.
struct RenderedCase {
    compare::CompareOptions implementation;
    compare::CompareOptions model;
    image::Frame trace;
    image::Frame exact;
    image::Frame raster;
};

scenes::ShadingMode modeOf(std::int64_t arg) {
    return std::array{scenes::ShadingMode::flat, scenes::ShadingMode::gouraud, scenes::ShadingMode::phong}.at(
        static_cast<std::size_t>(arg));
}

const RenderedCase& renderedCase(scenes::ShadingMode mode, int caseWidth, int caseHeight) {
    static std::map<std::tuple<scenes::ShadingMode, int, int>, RenderedCase> cases;
    auto key = std::tuple{mode, caseWidth, caseHeight};
    if (auto found = cases.find(key); found != cases.end()) return found->second;
    static raster::RasterRenderer rasterizer;
    scenes::Scene scene = scenes::parseSceneFile(fs::path(SHADECHECK_SOURCE_DIR) / "scenes/catalog/lecture/mytest3.scene");
    scene.width = caseWidth;
    scene.height = caseHeight;
    auto traced = [&](raytrace::TraceShading shading) {
        raytrace::TraceOptions options;
        options.shading = shading;
        options.allowedEffects = raster::RasterRenderer::renderedEffects();
        return raytrace::Tracer(scene, options).render();
    };
    // verify's options (verify/verifier.cpp): the budget's floor and its specular part for
    // the implementation error, one 8-bit level for the model error.
    compare::CompareOptions implementation;
    implementation.thresholds.fail = implementation.thresholds.warn =
        shading::implementationBudgetFloor(scene.lightingScale());
    implementation.specularRelativeError = shading::specularRelativeBudget(scene.maxShininess());
    compare::CompareOptions model;
    model.thresholds.fail = model.thresholds.warn = 1.0 / 255.0;
    RenderedCase c{implementation, model, traced(raytrace::traceShadingFor(mode)),
                   traced(raytrace::TraceShading::exact), rasterizer.render(scene, mode)};
    return cases.emplace(key, std::move(c)).first->second;
}

// CPU time of the whole process (every thread), in milliseconds: on a machine shared
// with other work the wall time includes waiting for a core, this does not.
double processCpuMs() {
    timespec t{};
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
    return static_cast<double>(t.tv_sec) * 1e3 + static_cast<double>(t.tv_nsec) * 1e-6;
}

void BM_CompareCase(benchmark::State& state) {
    const RenderedCase& c = renderedCase(modeOf(state.range(0)), 640, 480);
    double cpuMs = 0.0;
    for (auto _ : state) {
        const double cpu = processCpuMs();
        compare::Result implementation = compare::compare(c.trace, c.raster, c.implementation);
        compare::Result model = compare::compare(c.exact, c.raster, c.model);
        cpuMs += processCpuMs() - cpu;
        benchmark::DoNotOptimize(implementation.overall.mean);
        benchmark::DoNotOptimize(model.overall.mean);
    }
    state.counters["process_cpu_ms"] = cpuMs / static_cast<double>(state.iterations());
}

// The same case's two comparisons as verify runs them (Verifier::verifyCase): the model
// error on a second thread beside the implementation error. The target row (issue 18:
// a case compared in at most 10 ms); BM_CompareCase above runs them one after the other.
void BM_CompareCaseAsVerifyRunsIt(benchmark::State& state) {
    const RenderedCase& c = renderedCase(modeOf(state.range(0)), 640, 480);
    double cpuMs = 0.0;
    for (auto _ : state) {
        const double cpu = processCpuMs();
        std::future<compare::Result> model =
            std::async(std::launch::async, [&c] { return compare::compare(c.exact, c.raster, c.model); });
        compare::Result implementation = compare::compare(c.trace, c.raster, c.implementation);
        compare::Result modelError = model.get();
        cpuMs += processCpuMs() - cpu;
        benchmark::DoNotOptimize(implementation.overall.mean);
        benchmark::DoNotOptimize(modelError.overall.mean);
    }
    state.counters["process_cpu_ms"] = cpuMs / static_cast<double>(state.iterations());
}

// The statistics an explained comparison reports, without what finds and explains
// them, computed as compare() computes them: every pixel's and each class's in one walk
// on one thread, beside the interior's of each shading term on a second thread. What
// the classes, detectors and excess cost comes on top of these.
void measureExplainedStatistics(const RenderedCase& c, const compare::PixelClasses& classes) {
    constexpr unsigned oneThread = 1;
    std::future<void> overall = std::async(std::launch::async, [&] {
        const std::vector<std::string> color{"R", "G", "B"};
        const compare::OverallAndClasses stats = compare::measureOverallAndByClass(
            compare::planesOf(c.exact, c.raster, color), c.model.thresholds, classes, oneThread);
        benchmark::DoNotOptimize(stats.overall.mean);
    });
    for (const auto& layer : {image::aov::ambient, image::aov::diffuse, image::aov::specular}) {
        const std::vector<std::string> names(layer.begin(), layer.end());
        const compare::ErrorStats term =
            compare::measureClass(compare::planesOf(c.exact, c.raster, names), c.model.thresholds, classes,
                                  compare::PixelClass::interior, oneThread);
        benchmark::DoNotOptimize(term.mean);
    }
    overall.get();
}

// At 3840x2160, model error (trace exact against raster), classes and detectors
// included, beside the statistics alone on the same frames in the same iterations.
// Target: ratio (explained / statistics_ms) at most 2. Beside them, the statistics that
// the explained comparison reports, as it computes them (measureExplainedStatistics):
// ratio_floor, their time over the statistics alone, is what an explanation costs
// before it classifies a pixel or runs a detector.
// The first explained comparison of a process touches its working memory (about 150 MB
// at 4K: counters, masks, labels) fresh, which costs about 7 us per 4 KiB page on these
// VMs (PLATFORM_FACTS.md), once: it runs before the iterations, timed apart
// (first_explained_ms), so that the iterations measure what each later comparison of one
// size costs, as verify's later cases and a sweep's frames find it.
void BM_Compare4KExplainedBesideStatistics(benchmark::State& state) {
    const RenderedCase& c = renderedCase(modeOf(state.range(0)), 3840, 2160);
    compare::CompareOptions statistics = c.model;
    statistics.explain = false;
    const compare::PixelClasses classes =
        compare::classifyPixels(c.exact, c.raster, compare::surfaceMatchOf(c.exact, c.raster));
    const Clock::time_point first = Clock::now();
    benchmark::DoNotOptimize(compare::compare(c.exact, c.raster, c.model).overall.mean);
    state.counters["first_explained_ms"] = secondsSince(first) * 1e3;
    measureExplainedStatistics(c, classes);  // its counters, fresh the first time too
    double explainedMs = 0.0, statisticsMs = 0.0, reportedMs = 0.0;
    for (auto _ : state) {
        Clock::time_point start = Clock::now();
        compare::Result explained = compare::compare(c.exact, c.raster, c.model);
        const double elapsed = secondsSince(start);
        state.SetIterationTime(elapsed);
        explainedMs += elapsed * 1e3;
        start = Clock::now();
        compare::Result alone = compare::compare(c.exact, c.raster, statistics);
        statisticsMs += secondsSince(start) * 1e3;
        start = Clock::now();
        measureExplainedStatistics(c, classes);
        reportedMs += secondsSince(start) * 1e3;
        benchmark::DoNotOptimize(explained.overall.mean);
        benchmark::DoNotOptimize(alone.overall.mean);
    }
    const double n = static_cast<double>(state.iterations());
    state.counters["explained_ms"] = explainedMs / n;
    state.counters["statistics_ms"] = statisticsMs / n;
    state.counters["ratio"] = explainedMs / statisticsMs;
    state.counters["reported_statistics_ms"] = reportedMs / n;
    state.counters["ratio_floor"] = reportedMs / statisticsMs;
}

BENCHMARK(BM_SideBySide)->Arg(0)->Arg(1)->Iterations(5)->UseManualTime()->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ShadecheckCompareSerialRead)->Arg(0)->Arg(1)->Iterations(3)->UseRealTime()->Unit(benchmark::kMillisecond);
BENCHMARK(BM_StatisticsInMemory)->Iterations(5)->UseRealTime()->Unit(benchmark::kMillisecond);
BENCHMARK(BM_CompareCase)->DenseRange(0, 2)->MinTime(1.0)->UseRealTime()->Unit(benchmark::kMillisecond);
BENCHMARK(BM_CompareCaseAsVerifyRunsIt)->DenseRange(0, 2)->MinTime(1.0)->UseRealTime()->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Compare4KExplainedBesideStatistics)->Arg(1)->Iterations(8)->UseManualTime()->Unit(benchmark::kMillisecond);

// oiiotool's figure lines; ours printed by formatText in the same words.
std::map<std::string, std::string> figures(const std::string& text) {
    static const std::regex line(R"(^  (Mean error|RMS error|Peak SNR|Max error ) = (\S+)(?: @ \((\d+), (\d+), (\S+)\))?)");
    static const std::regex over(R"(^  (\d+) pixels \((\S+)%\) over (\S+)$)");
    std::map<std::string, std::string> found;
    std::stringstream in(text);
    std::string s;
    int overLines = 0;
    std::smatch m;
    while (std::getline(in, s)) {
        if (std::regex_search(s, m, line)) {
            found[m[1]] = m[2];
            if (m[3].matched) found["Max at"] = std::string(m[3]) + "," + std::string(m[4]) + "," + std::string(m[5]);
        } else if (std::regex_match(s, m, over)) {
            std::string key = overLines++ == 0 ? "warn" : "fail";
            found[key + " pixels"] = m[1];
            found[key + " percent"] = m[2];
        }
    }
    return found;
}

// Prints the side-by-side summary; false if the figures differ.
bool summarize() {
    bool equal = true;
    bool compared = false;
    // Both sides may use every core: shadecheck reads the two files at once, each on
    // hardware_concurrency() threads, and computes the statistics on as many; oiiotool
    // runs with its default thread count, which is the same.
    std::printf("\n3840x2160 float RGB EXR pair, statistics-only compare including file reading, "
                "%u hardware threads (both tools use them all)\n",
                std::thread::hardware_concurrency());
    for (image::ExrCompression c : {image::ExrCompression::zip, image::ExrCompression::none}) {
        std::string name = compressionName(c);
        double ours = median(seconds["shadecheck " + name]);
        double theirs = median(seconds["oiiotool " + name]);
        if (ours <= 0 || theirs <= 0 || !ourResult.contains(c)) continue;
        compared = true;
        std::printf("  %-4s  shadecheck %7.0f ms   oiiotool --diff %7.0f ms   speedup %.2fx (median of %zu)\n",
                    name.c_str(), ours * 1e3, theirs * 1e3, theirs / ours, seconds["oiiotool " + name].size());
        PairFiles files = pairFiles(c);
        auto mine = figures(report::formatText(ourResult.at(c), files.reference.string(), files.test.string()));
        auto theirFigures = figures(oiiotoolOutput[c]);
        for (const auto& [key, value] : theirFigures) {
            bool same = mine.contains(key) && mine[key] == value;
            std::printf("        %-13s oiiotool %-14s shadecheck %-14s %s\n", key.c_str(), value.c_str(),
                        mine.contains(key) ? mine[key].c_str() : "(none)", same ? "equal" : "DIFFERENT");
            equal = equal && same;
        }
        equal = equal && theirFigures.size() >= 9;
    }
    if (!compared) {
        std::printf("figures: not compared (the shadecheck and oiiotool runs were not both selected)\n");
        return true;
    }
    std::printf("figures: %s\n", equal ? "equal" : "DIFFERENT");
    return equal;
}

}  // namespace

int main(int argc, char** argv) {
    benchmark::Initialize(&argc, argv);
    if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    bool equal = summarize();
    std::error_code ignored;
    fs::remove_all(folder(), ignored);
    return equal ? 0 : 1;
}
