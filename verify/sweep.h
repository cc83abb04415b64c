// What accuracy costs in time: each shading mode at each tessellation level, timed in
// both engines and measured against the true surface (`shadecheck sweep`).
#pragma once

#include <cstddef>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "compare/detector.h"
#include "image/provenance.h"
#include "report/svg_plot.h"
#include "scenes/expect.h"
#include "scenes/parser.h"
#include "verify/memory_budget.h"
#include "verify/progress.h"

namespace shadecheck::verify {

struct SweepOptions {
    std::vector<scenes::ShadingMode> modes{scenes::ShadingMode::flat, scenes::ShadingMode::gouraud,
                                           scenes::ShadingMode::phong};
    std::vector<int> levels{2, 4, 8, 16, 32};  // tessellation levels (scenes/tessellation.h)
    int repeat = 5;                            // warm frames timed per engine and row
    scenes::ParseOptions parse;                // the level is set per row
    compare::DetectorOptions detectors;
    // Called with estimateSweep of the parsed levels before anything is rendered; it
    // throws (MemoryBudgetError) to refuse. Empty: no check.
    MemoryCheck checkMemory;
};

// Throws std::invalid_argument naming the field: no modes or levels, a level outside
// 1..maxTessellationLevel, repeat < 1.
void validate(const SweepOptions& options);

// Model error figures of one class (interior or overall) over R, G, B; nullopt when
// the class is empty.
struct ErrorFigures {
    std::optional<double> rms;
    std::optional<double> max;
    std::optional<double> p99;
};

struct SweepRow {
    scenes::ShadingMode mode = scenes::ShadingMode::phong;
    int level = 0;  // 0 when tessellation does not apply to the scene
    std::size_t triangles = 0;
    // Setup is the first frame (context on first use, program build, buffers): timed
    // apart. The frame times are the median of `repeat` warm frames into one reused
    // frame, the same machine and run for every row.
    double rasterSetupMs = 0.0;
    double rasterMs = 0.0;
    double traceSetupMs = 0.0;  // BVH build
    double traceMs = 0.0;       // trace in the same mode
    // Raster mode M against trace exact at the same level: the model error. For
    // spheres and ellipsoids exact is the analytic surface; for meshes (teapot, cube,
    // OBJ, triangles) it is the same mesh with interpolated normals.
    ErrorFigures interior;
    ErrorFigures overall;
    std::size_t missedHighlights = 0;
    double specularEnergyLost = 0.0;  // over the missed highlights
    bool paretoOptimal = false;       // set by markParetoFront
};

struct Sweep {
    std::string scene;  // the file
    SweepOptions options;
    // false when the scene has no sphere or teapot: every level is the same mesh, so
    // there is one row per mode (level 0) and no tessellation to recommend.
    bool tessellationApplies = true;
    std::vector<SweepRow> rows;  // modes outer, levels inner, in the options' order
    image::Provenance provenance;  // the run's and the scene file's (provenance.h)
};

// One line saying that tessellation does not apply, and why; empty when it does.
std::string tessellationNote(const Sweep& sweep);

// Renders and measures every (mode, level). Throws what the parser throws for a bad
// scene (scenes::SceneError), std::invalid_argument for bad options.
Sweep runSweep(const std::filesystem::path& scene, const SweepOptions& options, const Progress& progress = {});

// The error metrics a sweep can rank by: interior|overall . rms|max|p99.
bool isSweepMetric(std::string_view metric);
// Throws std::invalid_argument for an unknown metric; nullopt for an empty class.
std::optional<double> errorOf(const SweepRow& row, std::string_view metric);

// Marks the rows no other row beats in both raster time and `metric` (lower is
// better in both; equal in both is not beaten).
void markParetoFront(Sweep& sweep, std::string_view metric);

// The row with the lowest raster frame time whose `metric` is at most target, or
// null when none reaches it.
const SweepRow* cheapestWithin(const Sweep& sweep, std::string_view metric, double target);

// Terminal table, CSV (a header line, one line per row) and JSON ("shadecheck.sweep").
std::string formatTable(const Sweep& sweep, std::string_view metric);
std::string toCsv(const Sweep& sweep);
std::string toJsonText(const Sweep& sweep, std::string_view metric);

// Error (metric) against raster frame time, log-log, a line per mode, points labelled
// with their level, the Pareto front ringed and joined by a dashed line.
std::vector<report::PlotSeries> plotSeries(const Sweep& sweep, std::string_view metric);
report::PlotAxes plotAxes(const Sweep& sweep, std::string_view metric);

}  // namespace shadecheck::verify
