// The highlight law's experiment: one highlight per render, placed across a mesh cell.
#include "verify/highlight_law.h"

#include <cmath>
#include <cstdio>
#include <numbers>
#include <sstream>
#include <stdexcept>

#include <glm/glm.hpp>
#include <nlohmann/json.hpp>

#include "compare/compare.h"
#include "compare/number_format.h"
#include "image/aov.h"
#include "raster/raster_renderer.h"
#include "raytrace/tracer.h"
#include "report/json_report.h"
#include "scenes/camera.h"
#include "scenes/tessellation.h"
#include "verify/provenance.h"

namespace shadecheck::verify {

namespace {

constexpr double pi = std::numbers::pi;

scenes::Object& theSphere(scenes::Scene& scene) {
    if (scene.objects.size() != 1 || !scene.objects[0].sphere) {
        throw std::invalid_argument(scene.sourceName +
                                    ": the highlight law needs a scene of exactly one object, a sphere");
    }
    return scene.objects[0];
}

// The unit direction at polar angle theta (from +z) and azimuth phi, as the mesh's.
glm::dvec3 direction(double theta, double phi) {
    return {std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi), std::cos(theta)};
}

}  // namespace

double lobeHalfWidth(double shininess) { return std::sqrt(2.0 * std::numbers::ln2 / shininess); }

double vertexSpacing(int level) { return pi / (2.0 * level); }

void validate(const HighlightLawOptions& options) {
    if (options.shininess.empty()) throw std::invalid_argument("--shininess: at least one value is needed");
    for (double n : options.shininess) {
        if (!(n > 0.0) || !std::isfinite(n)) {
            throw std::invalid_argument("--shininess: " + compare::formatNumber(n, 4) + " is not a positive number (the lobe has no width)");
        }
    }
    if (options.levels.empty()) throw std::invalid_argument("--tessellation: at least one level is needed");
    for (int level : options.levels) {
        if (level < 1 || level > scenes::maxTessellationLevel) {
            throw std::invalid_argument("--tessellation: level " + std::to_string(level) + " is outside 1.." +
                                        std::to_string(scenes::maxTessellationLevel));
        }
    }
    if (options.positionsPerSide < 1 || options.positionsPerSide > 16) {
        throw std::invalid_argument("--positions: expected 1..16 highlight positions per side of a cell");
    }
}

std::vector<HighlightLawRow> runHighlightLaw(const std::filesystem::path& scenePath, const HighlightLawOptions& options,
                                             const Progress& progress) {
    validate(options);
    std::vector<scenes::Scene> scenes;
    for (int level : options.levels) {
        scenes::ParseOptions parse = options.parse;
        parse.tessellationLevel = level;
        scenes.push_back(scenes::parseSceneFile(scenePath, parse));
        theSphere(scenes.back());
    }
    if (options.checkMemory) options.checkMemory(estimateSweep(scenes));
    const int k = options.positionsPerSide;
    const std::size_t total = scenes.size() * options.shininess.size();
    std::size_t done = 0;
    raster::RasterRenderer raster;
    std::vector<HighlightLawRow> rows;
    for (double n : options.shininess) {
        for (std::size_t l = 0; l < scenes.size(); ++l) {
            scenes::Scene scene = scenes[l];
            scenes::Object& sphere = theSphere(scene);
            sphere.material.shininess = static_cast<float>(n);
            sphere.material.specular = glm::vec3(1.0f);
            const glm::dmat4 modelView(scenes::modelViewMatrix(scene.camera.view, sphere.model));
            const glm::dmat3 normalMatrix(scenes::normalMatrix(glm::mat4(modelView)));
            const glm::dvec3 center(sphere.sphere->center);
            const double radius = sphere.sphere->radius;

            // The mesh cell under the point facing the eye, away from the poles' fans.
            const int level = options.levels[l];
            const double spacing = vertexSpacing(level);
            const glm::dvec3 eye = glm::dvec3(glm::inverse(modelView) * glm::dvec4(0, 0, 0, 1));
            const glm::dvec3 facing = glm::normalize(eye - center);
            const int stacks = 2 * level;
            int cellTheta = static_cast<int>(std::floor(std::acos(facing.z) / spacing));
            if (stacks > 2) cellTheta = std::clamp(cellTheta, 1, stacks - 2);
            double phi0 = std::atan2(facing.y, facing.x);
            const int cellPhi = static_cast<int>(std::floor(phi0 / spacing));

            HighlightLawRow row;
            row.shininess = n;
            row.level = level;
            row.spacing = spacing;
            row.halfWidth = lobeHalfWidth(n);
            row.shininessTimesSpacingSquared = n * spacing * spacing;
            double keptSum = 0.0;
            for (int a = 0; a < k; ++a) {
                for (int b = 0; b < k; ++b) {
                    const double theta = (cellTheta + (a + 0.5) / k) * spacing;
                    const double phi = (cellPhi + (b + 0.5) / k) * spacing;
                    const glm::dvec3 normalObject = direction(theta, phi);
                    const glm::dvec3 point = glm::dvec3(modelView * glm::dvec4(center + radius * normalObject, 1.0));
                    const glm::dvec3 normal = glm::normalize(normalMatrix * normalObject);
                    const glm::dvec3 toEye = glm::normalize(-point);
                    // L is E mirrored about N, so that H = normalize(L + E) = N there:
                    // the true surface's peak sits exactly at this point.
                    const glm::dvec3 toLight = glm::normalize(2.0 * glm::dot(normal, toEye) * normal - toEye);
                    scenes::Light light;
                    light.type = scenes::LightType::directional;
                    light.direction = glm::vec3(toLight);
                    light.color = glm::vec3(1.0f);
                    scene.lights = {light};
                    scene.effects.attenuation = false;
                    scene.effects.spotLights = false;

                    image::Frame gouraud = raster.render(scene, scenes::ShadingMode::gouraud);
                    raytrace::TraceOptions exactOptions;
                    exactOptions.shading = raytrace::TraceShading::exact;
                    exactOptions.allowedEffects = scenes::Effects{};
                    image::Frame exact = raytrace::trace(scene, exactOptions);
                    compare::CompareOptions compareOptions;
                    compareOptions.detectors = options.detectors;
                    compare::Result result = compare::compare(exact, gouraud, compareOptions);
                    ++row.highlights;
                    if (result.artifacts && result.artifacts->missedHighlight.count() > 0) ++row.missed;
                    const double truePeak = compare::peakSpecularLuminance(exact);
                    keptSum += truePeak > 0.0 ? compare::peakSpecularLuminance(gouraud) / truePeak : 0.0;
                }
            }
            row.missedFraction = static_cast<double>(row.missed) / row.highlights;
            row.peakKept = keptSum / row.highlights;
            rows.push_back(row);
            if (progress) progress(++done, total);
        }
    }
    return rows;
}

std::string formatLawTable(const std::vector<HighlightLawRow>& rows) {
    std::ostringstream out;
    char line[200];
    std::snprintf(line, sizeof line, "%10s %6s %10s %10s %9s %9s %8s %8s %10s\n", "shininess", "level", "Delta deg",
                  "alpha deg", "Delta/a", "n Delta^2", "missed", "of", "peak kept");
    out << line;
    for (const HighlightLawRow& r : rows) {
        std::snprintf(line, sizeof line, "%10s %6d %10s %10s %9s %9s %8d %8d %10s\n", compare::formatNumber(r.shininess, 4).c_str(), r.level,
                      compare::formatNumber(r.spacing * 180 / pi, 4).c_str(), compare::formatNumber(r.halfWidth * 180 / pi, 4).c_str(),
                      compare::formatNumber(r.spacing / r.halfWidth, 4).c_str(), compare::formatNumber(r.shininessTimesSpacingSquared, 4).c_str(), r.missed,
                      r.highlights, compare::formatNumber(r.peakKept, 4).c_str());
        out << line;
    }
    return out.str();
}

std::string lawCsv(const std::vector<HighlightLawRow>& rows) {
    std::ostringstream out;
    out << "shininess,level,spacing_rad,half_width_rad,n_delta2,highlights,missed,missed_fraction,peak_kept\n";
    for (const HighlightLawRow& r : rows) {
        char line[256];
        std::snprintf(line, sizeof line, "%.9g,%d,%.9g,%.9g,%.9g,%d,%d,%.9g,%.9g\n", r.shininess, r.level, r.spacing,
                      r.halfWidth, r.shininessTimesSpacingSquared, r.highlights, r.missed, r.missedFraction,
                      r.peakKept);
        out << line;
    }
    return out.str();
}

std::string lawJsonText(const std::vector<HighlightLawRow>& rows, const std::string& scene) {
    nlohmann::json list = nlohmann::json::array();
    for (const HighlightLawRow& r : rows) {
        list.push_back({{"shininess", r.shininess},
                        {"level", r.level},
                        {"spacing_rad", r.spacing},
                        {"half_width_rad", r.halfWidth},
                        {"n_delta2", r.shininessTimesSpacingSquared},
                        {"highlights", r.highlights},
                        {"missed", r.missed},
                        {"missed_fraction", r.missedFraction},
                        {"peak_kept", r.peakKept}});
    }
    image::Provenance record = runProvenance();
    record.append(sceneProvenance(scene));
    nlohmann::json j = {{"schema", "shadecheck.highlight_law"}, {"version", 1}, {"scene", scene}, {"rows", list},
                        {"provenance", report::provenanceJson(record)}};
    return report::jsonText(j);
}

std::vector<report::PlotSeries> lawPlotSeries(const std::vector<HighlightLawRow>& rows) {
    std::vector<report::PlotSeries> series;
    for (const HighlightLawRow& r : rows) {
        std::string name = "n = " + compare::formatNumber(r.shininess, 4);
        if (series.empty() || series.back().name != name) series.push_back({name, {}, false, true});
        series.back().points.push_back({r.shininessTimesSpacingSquared, r.missedFraction, "", false});
    }
    return series;
}

report::PlotAxes lawPlotAxes(const std::string& scene) {
    return {std::filesystem::path(scene).filename().string() + ": highlights Gouraud misses",
            "n Delta^2 (shininess x vertex spacing^2, radians^2)", "fraction of highlights missed", true, false, ""};
}

}  // namespace shadecheck::verify
