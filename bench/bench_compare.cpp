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
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <benchmark/benchmark.h>
#include <unistd.h>

#include "compare/compare.h"
#include "compare/read_pair.h"
#include "report/text_report.h"
#include "image/exr_io.h"
#include "image/png_io.h"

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

BENCHMARK(BM_SideBySide)->Arg(0)->Arg(1)->Iterations(5)->UseManualTime()->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ShadecheckCompareSerialRead)->Arg(0)->Arg(1)->Iterations(3)->UseRealTime()->Unit(benchmark::kMillisecond);
BENCHMARK(BM_StatisticsInMemory)->Iterations(5)->UseRealTime()->Unit(benchmark::kMillisecond);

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
