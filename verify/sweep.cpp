// The accuracy-versus-time sweep: timing harness and its reports.
#include "verify/sweep.h"

#include <algorithm>
#include <cstdio>
#include <sstream>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "compare/compare.h"
#include "compare/number_format.h"
#include "image/aov.h"
#include "raster/raster_renderer.h"
#include "raytrace/tracer.h"
#include "report/json_report.h"
#include "scenes/tessellation.h"
#include "verify/clock.h"
#include "verify/provenance.h"

namespace shadecheck::verify {

namespace {

using scenes::ShadingMode;

// The median of the samples (the mean of the middle two for an even count): robust to
// the one slow frame a noisy VM throws in.
double median(std::vector<double> samples) {
    std::sort(samples.begin(), samples.end());
    std::size_t n = samples.size();
    return n % 2 ? samples[n / 2] : (samples[n / 2 - 1] + samples[n / 2]) / 2.0;
}

// Like with like: the tracer simulates only what the rasterizer can show too.
constexpr scenes::Effects rasterizable = raster::RasterRenderer::renderedEffects();

ErrorFigures figuresOf(const compare::ErrorStats& s) {
    return {s.rms, s.max ? std::optional<double>(s.max->error) : std::nullopt, s.p99};
}

// A table cell for a figure that may be missing (an empty class): "-".
std::string tableFigure(std::optional<double> value) { return value ? compare::formatNumber(*value, 3) : "-"; }

// The row's level, "-" where tessellation does not apply.
std::string levelText(const SweepRow& row) { return row.level > 0 ? std::to_string(row.level) : "-"; }

nlohmann::json number(std::optional<double> value) {
    return value ? report::jsonNumber(*value) : nlohmann::json(nullptr);
}

nlohmann::json figuresJson(const ErrorFigures& f) {
    return {{"rms", number(f.rms)}, {"max", number(f.max)}, {"p99", number(f.p99)}};
}

}  // namespace

void validate(const SweepOptions& options) {
    if (options.modes.empty()) throw std::invalid_argument("--modes: at least one shading mode is needed");
    if (options.levels.empty()) throw std::invalid_argument("--tessellation: at least one level is needed");
    for (int level : options.levels) {
        if (level < 1 || level > scenes::maxTessellationLevel) {
            throw std::invalid_argument("--tessellation: level " + std::to_string(level) + " is outside 1.." +
                                        std::to_string(scenes::maxTessellationLevel));
        }
    }
    if (options.repeat < 1) throw std::invalid_argument("--repeat: at least 1 frame must be timed");
}

Sweep runSweep(const std::filesystem::path& scenePath, const SweepOptions& options, const Progress& progress) {
    validate(options);
    Sweep sweep{scenePath.string(), options, true, {}, runProvenance()};
    sweep.provenance.append(sceneProvenance(scenePath.string()));
    // Every level is parsed before anything is rendered: a bad scene fails at once.
    std::vector<scenes::Scene> scenes;
    for (int level : options.levels) {
        scenes::ParseOptions parse = options.parse;
        parse.tessellationLevel = level;
        scenes.push_back(scenes::parseSceneFile(scenePath, parse));
        // Identical meshes at every level: one level is the whole sweep.
        if (!scenes.front().tessellationApplies()) {
            sweep.tessellationApplies = false;
            break;
        }
    }
    if (options.checkMemory) options.checkMemory(estimateSweep(scenes));
    const std::size_t levelCount = scenes.size();
    raster::RasterRenderer raster;
    const std::size_t total = levelCount * options.modes.size();
    std::size_t done = 0;
    std::vector<SweepRow> rows(total);
    for (std::size_t l = 0; l < scenes.size(); ++l) {
        const scenes::Scene& scene = scenes[l];
        raytrace::TraceOptions exactOptions;
        exactOptions.shading = raytrace::TraceShading::exact;
        exactOptions.allowedEffects = rasterizable;
        const image::Frame exact = raytrace::trace(scene, exactOptions);
        for (std::size_t m = 0; m < options.modes.size(); ++m) {
            const ShadingMode mode = options.modes[m];
            SweepRow& row = rows[m * levelCount + l];
            row.mode = mode;
            row.level = sweep.tessellationApplies ? options.levels[l] : 0;
            row.triangles = scene.triangleCount();

            image::Frame rasterFrame = image::aov::makeRenderFrame(scene.width, scene.height);
            Clock::time_point start = Clock::now();
            raster.renderInto(scene, mode, rasterFrame);
            row.rasterSetupMs = msSince(start);
            std::vector<double> samples;
            for (int i = 0; i < options.repeat; ++i) {
                start = Clock::now();
                raster.renderInto(scene, mode, rasterFrame);
                samples.push_back(msSince(start));
            }
            row.rasterMs = median(samples);

            raytrace::TraceOptions traceOptions;
            traceOptions.shading = raytrace::traceShadingFor(mode);
            traceOptions.allowedEffects = rasterizable;
            raytrace::Tracer tracer(scene, traceOptions);
            row.traceSetupMs = tracer.buildMs();
            image::Frame traceFrame = image::aov::makeRenderFrame(scene.width, scene.height);
            tracer.render(traceFrame);  // warm: first-touch of the frame and the BVH
            samples.clear();
            for (int i = 0; i < options.repeat; ++i) {
                start = Clock::now();
                tracer.render(traceFrame);
                samples.push_back(msSince(start));
            }
            row.traceMs = median(samples);

            compare::CompareOptions compareOptions;
            compareOptions.detectors = options.detectors;
            const compare::Result model = compare::compare(exact, rasterFrame, compareOptions);
            row.overall = figuresOf(model.overall);
            if (model.classes) row.interior = figuresOf(model.classes->interior);
            if (model.artifacts) {
                row.missedHighlights = model.artifacts->missedHighlight.count();
                row.specularEnergyLost = model.artifacts->missedHighlight.energyLost;
            }
            if (progress) progress(++done, total);
        }
    }
    sweep.rows = std::move(rows);
    return sweep;
}

bool isSweepMetric(std::string_view metric) {
    for (std::string_view c : {"interior.", "overall."}) {
        for (std::string_view f : {"rms", "max", "p99"}) {
            if (metric == std::string(c) + std::string(f)) return true;
        }
    }
    return false;
}

std::optional<double> errorOf(const SweepRow& row, std::string_view metric) {
    if (!isSweepMetric(metric)) {
        throw std::invalid_argument("unknown sweep metric '" + std::string(metric) +
                                    "', expected interior|overall . rms|max|p99");
    }
    const ErrorFigures& f = metric.starts_with("interior.") ? row.interior : row.overall;
    std::string_view figure = metric.substr(metric.find('.') + 1);
    return figure == "rms" ? f.rms : figure == "max" ? f.max : f.p99;
}

void markParetoFront(Sweep& sweep, std::string_view metric) {
    for (SweepRow& row : sweep.rows) {
        std::optional<double> error = errorOf(row, metric);
        row.paretoOptimal = error.has_value();
        if (!error) continue;
        for (const SweepRow& other : sweep.rows) {
            std::optional<double> otherError = errorOf(other, metric);
            if (!otherError || &other == &row) continue;
            bool noWorse = other.rasterMs <= row.rasterMs && *otherError <= *error;
            bool better = other.rasterMs < row.rasterMs || *otherError < *error;
            if (noWorse && better) {
                row.paretoOptimal = false;
                break;
            }
        }
    }
}

const SweepRow* cheapestWithin(const Sweep& sweep, std::string_view metric, double target) {
    const SweepRow* best = nullptr;
    for (const SweepRow& row : sweep.rows) {
        std::optional<double> error = errorOf(row, metric);
        if (!error || *error > target) continue;
        if (!best || row.rasterMs < best->rasterMs) best = &row;
    }
    return best;
}

std::string tessellationNote(const Sweep& sweep) {
    if (sweep.tessellationApplies) return "";
    return "tessellation does not apply: " + std::filesystem::path(sweep.scene).filename().string() +
           " has no sphere or teapot, so every level is the same mesh; one row per mode";
}

std::string formatTable(const Sweep& sweep, std::string_view metric) {
    std::ostringstream out;
    char line[256];
    std::snprintf(line, sizeof line, "%-8s %5s %9s %11s %9s %11s %9s %9s %9s %9s %9s %6s %9s %s\n", "mode", "level",
                  "triangles", "raster ms", "(setup)", "trace ms", "(build)", "int.rms", "int.max", "int.p99",
                  "all.rms", "missed", "lost", "pareto");
    out << sweep.scene << ": model error against trace exact; times: median of " << sweep.options.repeat
        << " warm frames; pareto on raster time and " << metric << "\n";
    if (!sweep.tessellationApplies) out << tessellationNote(sweep) << "\n";
    out << line;
    for (const SweepRow& r : sweep.rows) {
        std::snprintf(line, sizeof line, "%-8s %5s %9zu %11s %9s %11s %9s %9s %9s %9s %9s %6zu %9s %s\n",
                      std::string(scenes::toString(r.mode)).c_str(), levelText(r).c_str(), r.triangles,
                      compare::formatFixed(r.rasterMs, 2).c_str(),
                      compare::formatFixed(r.rasterSetupMs, 1).c_str(), compare::formatFixed(r.traceMs, 2).c_str(), compare::formatFixed(r.traceSetupMs, 1).c_str(),
                      tableFigure(r.interior.rms).c_str(), tableFigure(r.interior.max).c_str(), tableFigure(r.interior.p99).c_str(),
                      tableFigure(r.overall.rms).c_str(), r.missedHighlights, tableFigure(r.specularEnergyLost).c_str(),
                      r.paretoOptimal ? "*" : "");
        out << line;
    }
    return out.str();
}

std::string toCsv(const Sweep& sweep) {
    std::ostringstream out;
    out << "mode,level,triangles,raster_ms,raster_setup_ms,trace_ms,trace_setup_ms,interior_rms,interior_max,"
           "interior_p99,overall_rms,overall_max,overall_p99,missed_highlights,specular_energy_lost,pareto\n";
    auto cell = [](std::optional<double> v) { return v ? compare::formatNumber(*v, 9) : std::string(); };
    for (const SweepRow& r : sweep.rows) {
        out << scenes::toString(r.mode) << "," << (r.level > 0 ? std::to_string(r.level) : "") << "," << r.triangles << "," << cell(r.rasterMs) << ","
            << cell(r.rasterSetupMs) << "," << cell(r.traceMs) << "," << cell(r.traceSetupMs) << ","
            << cell(r.interior.rms) << "," << cell(r.interior.max) << "," << cell(r.interior.p99) << ","
            << cell(r.overall.rms) << "," << cell(r.overall.max) << "," << cell(r.overall.p99) << ","
            << r.missedHighlights << "," << cell(r.specularEnergyLost) << "," << (r.paretoOptimal ? 1 : 0) << "\n";
    }
    return out.str();
}

std::string toJsonText(const Sweep& sweep, std::string_view metric) {
    nlohmann::json rows = nlohmann::json::array();
    for (const SweepRow& r : sweep.rows) {
        rows.push_back({{"mode", scenes::toString(r.mode)},
                        {"level", r.level > 0 ? nlohmann::json(r.level) : nlohmann::json(nullptr)},
                        {"triangles", r.triangles},
                        {"raster_ms", r.rasterMs},
                        {"raster_setup_ms", r.rasterSetupMs},
                        {"trace_ms", r.traceMs},
                        {"trace_setup_ms", r.traceSetupMs},
                        {"interior", figuresJson(r.interior)},
                        {"overall", figuresJson(r.overall)},
                        {"missed_highlights", r.missedHighlights},
                        {"specular_energy_lost", r.specularEnergyLost},
                        {"pareto", r.paretoOptimal}});
    }
    nlohmann::json modes = nlohmann::json::array();
    for (ShadingMode m : sweep.options.modes) modes.push_back(scenes::toString(m));
    nlohmann::json j = {{"schema", "shadecheck.sweep"}, {"version", 1},      {"scene", sweep.scene},
                        {"repeat", sweep.options.repeat}, {"modes", modes}, {"levels", sweep.options.levels},
                        {"pareto_metric", metric},       {"rows", rows},
                        {"provenance", report::provenanceJson(sweep.provenance)}};
    j["tessellation_applies"] = sweep.tessellationApplies;
    j["note"] = sweep.tessellationApplies ? nlohmann::json(nullptr) : nlohmann::json(tessellationNote(sweep));
    return report::jsonText(j);
}

std::vector<report::PlotSeries> plotSeries(const Sweep& sweep, std::string_view metric) {
    std::vector<report::PlotSeries> series;
    for (ShadingMode mode : sweep.options.modes) {
        report::PlotSeries s{std::string(scenes::toString(mode)), {}, false, true};
        for (const SweepRow& r : sweep.rows) {
            if (r.mode != mode) continue;
            std::optional<double> error = errorOf(r, metric);
            s.points.push_back({r.rasterMs, error.value_or(0.0), r.level > 0 ? levelText(r) : "", r.paretoOptimal});
        }
        series.push_back(std::move(s));
    }
    report::PlotSeries front{"Pareto front", {}, true, false};
    for (const SweepRow& r : sweep.rows) {
        if (r.paretoOptimal) front.points.push_back({r.rasterMs, *errorOf(r, metric), "", false});
    }
    std::sort(front.points.begin(), front.points.end(),
              [](const report::PlotPoint& a, const report::PlotPoint& b) { return a.x < b.x; });
    if (!front.points.empty()) series.push_back(std::move(front));
    return series;
}

report::PlotAxes plotAxes(const Sweep& sweep, std::string_view metric) {
    return {std::filesystem::path(sweep.scene).filename().string() + ": error against time (labels: tessellation level)",
            "raster frame time (ms, median of " + std::to_string(sweep.options.repeat) + ")",
            "model error, " + std::string(metric) + " (linear radiance)", true, true, "on the Pareto front"};
}

}  // namespace shadecheck::verify
