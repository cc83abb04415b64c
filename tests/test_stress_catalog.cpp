// The stress catalog (scenes/catalog/stress/, docs/PRECISION.md section 7): inputs at the
// edge of what the formula and float can do. For every scene, in every mode, in both
// engines: no NaN or Inf in any layer, and the same bits on every run (DESIGN.md,
// "Determinism"). The implementation-error budget is gated by `shadecheck verify` (the
// scenes' expect lines, CTest verify/stress/<mode>); the one documented exception, a c0 = 0
// light close to a surface, has its own gate here.
#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "image/frame.h"
#include "raster/raster_renderer.h"
#include "raytrace/tracer.h"
#include "scenes/parser.h"
#include "scenes/scene.h"
#include "shading/precision_budget.h"

namespace {

using namespace shadecheck;
namespace fs = std::filesystem;

const fs::path kStress = fs::path(SHADECHECK_SOURCE_DIR) / "scenes" / "catalog" / "stress";

// Every .scene under the stress folder (exceptions/ included), relative to it, sorted.
std::vector<std::string> stressScenes() {
    std::vector<std::string> names;
    if (!fs::is_directory(kStress)) return names;
    for (const auto& entry : fs::recursive_directory_iterator(kStress)) {
        if (entry.path().extension() == ".scene") names.push_back(fs::relative(entry.path(), kStress).generic_string());
    }
    std::sort(names.begin(), names.end());
    return names;
}

// The first channel and pixel where two frames differ in their bits (NaN payloads
// included), or "" if they are bit-identical.
std::string firstDifference(const image::Frame& a, const image::Frame& b) {
    if (a.width() != b.width() || a.height() != b.height()) return "different sizes";
    if (a.channelNames() != b.channelNames()) return "different channels";
    for (const std::string& name : a.channelNames()) {
        const std::span<const float> x = a.channel(name), y = b.channel(name);
        for (std::size_t i = 0; i < x.size(); ++i) {
            if (std::bit_cast<std::uint32_t>(x[i]) != std::bit_cast<std::uint32_t>(y[i])) {
                char text[160];
                std::snprintf(text, sizeof text, "%s at (%zu, %zu): %.9g vs %.9g", name.c_str(),
                              i % static_cast<std::size_t>(a.width()), i / static_cast<std::size_t>(a.width()),
                              static_cast<double>(x[i]), static_cast<double>(y[i]));
                return text;
            }
        }
    }
    return "";
}

// How many values of all layers are NaN or infinite, and the first of them.
std::string nonFinite(const image::Frame& frame) {
    std::size_t count = 0;
    std::string first;
    for (const std::string& name : frame.channelNames()) {
        const std::span<const float> values = frame.channel(name);
        for (std::size_t i = 0; i < values.size(); ++i) {
            if (std::isfinite(values[i])) continue;
            if (count++ == 0) {
                first = name + " at (" + std::to_string(i % static_cast<std::size_t>(frame.width())) + ", " +
                        std::to_string(i / static_cast<std::size_t>(frame.width())) + ") = " +
                        std::to_string(values[i]);
            }
        }
    }
    return count == 0 ? "" : std::to_string(count) + " values, the first " + first;
}

raster::RasterRenderer& renderer() {
    static raster::RasterRenderer instance;  // one GL context per process anyway
    return instance;
}

constexpr scenes::ShadingMode kModes[] = {scenes::ShadingMode::flat, scenes::ShadingMode::gouraud,
                                          scenes::ShadingMode::phong};

// ---------------------------------------------------------------------------------
// The catalog itself: enough scenes, each saying what it tests, each gated.

TEST(StressCatalog, HasItsScenesEachWithAHazardAndGates) {
    const std::vector<std::string> names = stressScenes();
    int gated = 0;
    for (const std::string& name : names) {
        std::ifstream in(kStress / name);
        std::string first;
        std::getline(in, first);
        EXPECT_TRUE(first.starts_with("# Hazard: ")) << name << " starts with '" << first << "'";
        const scenes::Scene scene = scenes::parseSceneFile(kStress / name);
        if (name.starts_with("exceptions/")) {
            // Gated here, not by verify: its implementation error is outside the budget
            // by construction (docs/PRECISION.md section 7).
            EXPECT_TRUE(scene.expectations.empty()) << name;
            continue;
        }
        ++gated;
        // verify's CTest cases exist for every mode of a scene with expect lines; each
        // mode gets at least one gate of the scene's own.
        for (scenes::ShadingMode mode : kModes) {
            EXPECT_TRUE(std::any_of(scene.expectations.begin(), scene.expectations.end(),
                                    [&](const scenes::Expectation& e) { return e.mode == mode; }))
                << name << " has no expect line for " << scenes::toString(mode);
        }
    }
    EXPECT_GE(gated, 15);
}

// ---------------------------------------------------------------------------------
// Every scene, both engines, every mode: finite, and the same bits twice.

class StressScene : public ::testing::TestWithParam<std::string> {};

TEST_P(StressScene, RasterIsFiniteAndRepeatable) {
    const scenes::Scene scene = scenes::parseSceneFile(kStress / GetParam());
    for (scenes::ShadingMode mode : kModes) {
        const image::Frame first = renderer().render(scene, mode);
        // A second render with the programs and buffers cached, and a third from a
        // fresh renderer (programs built again).
        const image::Frame again = renderer().render(scene, mode);
        raster::RasterRenderer fresh;
        const image::Frame rebuilt = fresh.render(scene, mode);
        EXPECT_EQ(nonFinite(first), "") << scenes::toString(mode);
        EXPECT_EQ(firstDifference(first, again), "") << scenes::toString(mode) << ", second render";
        EXPECT_EQ(firstDifference(first, rebuilt), "") << scenes::toString(mode) << ", fresh renderer";
    }
}

TEST_P(StressScene, TraceIsFiniteAndRepeatable) {
    const scenes::Scene scene = scenes::parseSceneFile(kStress / GetParam());
    // What verify traces: the effects the rasterizer shows too, and every effect the
    // scene calls for (its "effects" comparison).
    const scenes::Effects rasterLike{true, false, false, true};
    const scenes::Effects every{true, true, true, true};
    for (raytrace::TraceShading shading : {raytrace::TraceShading::flat, raytrace::TraceShading::gouraud,
                                           raytrace::TraceShading::phong, raytrace::TraceShading::exact}) {
        for (const scenes::Effects& effects : {rasterLike, every}) {
            raytrace::TraceOptions options;
            options.shading = shading;
            options.allowedEffects = effects;
            const image::Frame all = raytrace::trace(scene, options);
            options.threads = 1;
            const image::Frame one = raytrace::trace(scene, options);
            const std::string what = std::string(raytrace::toString(shading)) + " with " + scenes::toString(effects);
            EXPECT_EQ(nonFinite(all), "") << what;
            EXPECT_EQ(firstDifference(all, one), "") << what << ": all threads vs one";
        }
    }
}

// ---------------------------------------------------------------------------------
// The documented exceptions (docs/PRECISION.md section 7): scenes whose implementation
// error is outside the budget by construction, each held to a bound of its own that
// says where the error comes from.

const scenes::ShadingMode kPhong = scenes::ShadingMode::phong;

struct FramePair {
    image::Frame raster, trace;
};

// Raster mode M against trace mode M with the effects verify traces by default.
FramePair render(const scenes::Scene& scene, scenes::ShadingMode mode) {
    raytrace::TraceOptions options;
    options.shading = mode == scenes::ShadingMode::flat      ? raytrace::TraceShading::flat
                      : mode == scenes::ShadingMode::gouraud ? raytrace::TraceShading::gouraud
                                                             : raytrace::TraceShading::phong;
    options.allowedEffects = {true, false, false, true};
    return {renderer().render(scene, mode), raytrace::trace(scene, options)};
}

glm::vec3 pixel(const image::Frame& f, const char* layer, int x, int y) {
    const std::string l(layer);
    if (l.empty()) return {f.at("R", x, y), f.at("G", x, y), f.at("B", x, y)};
    return {f.at(l + ".X", x, y), f.at(l + ".Y", x, y), f.at(l + ".Z", x, y)};
}

// A strict interior: covered in both frames, and the same object and triangle over the
// whole 3x3 neighbourhood in both (compare/'s interior, decided per pixel, holds these
// and more); the pixels where a surface point is unambiguous in both engines.
bool interior(const FramePair& f, int x, int y) {
    if (x < 1 || y < 1 || x + 1 >= f.trace.width() || y + 1 >= f.trace.height()) return false;
    const float object = f.trace.at("objectID", x, y), prim = f.trace.at("primID", x, y);
    if (object < 0.0f) return false;
    for (int dy = -1; dy <= 1; ++dy) {
        for (int dx = -1; dx <= 1; ++dx) {
            for (const image::Frame* frame : {&f.raster, &f.trace}) {
                if (frame->at("A", x + dx, y + dy) != 1.0f || frame->at("objectID", x + dx, y + dy) != object ||
                    frame->at("primID", x + dx, y + dy) != prim)
                    return false;
            }
        }
    }
    return true;
}

double colorError(const FramePair& f, int x, int y) {
    const glm::dvec3 d = glm::abs(glm::dvec3(pixel(f.raster, "", x, y)) - glm::dvec3(pixel(f.trace, "", x, y)));
    return std::max({d.x, d.y, d.z});
}

double largest(glm::vec3 v) { return std::max({double(v.x), double(v.y), double(v.z)}); }

// The radiance the lit terms reach in the traced frame: what Scene::lightingScale bounds
// for scenes whose attenuation is bounded (c0 > 0), measured where it is not.
double peakRadiance(const image::Frame& trace) {
    double peak = 0.0;
    for (const char* layer : {"diffuse", "specular"}) {
        for (const char* c : {".R", ".G", ".B"}) {
            for (float v : trace.channel(std::string(layer) + c)) peak = std::max(peak, double(v));
        }
    }
    return peak;
}

// The conditioning of the formula with respect to the surface point P, which the two
// engines compute differently (GL interpolates it, the tracer intersects the ray), for
// one pixel: a change dP turns L by |dP| / d and E by |dP| / |P|, changes the
// attenuation 1/(c0 + c1 d + c2 d^2) by at most 2 |dP| / d of itself (its logarithmic
// slope in d is at most 2/d for c >= 0), and turns H by (|dL| + |dE|) / |L + E|, which
// the lobe multiplies by s. So each light's terms change by at most
//     U (3 + 2 s / |L + E|) |dP| / min(d, |P|),   U = color * atten(d) * max(kd, ks),
// to first order. The bound adds the budget for everything else (the normal's
// interpolation, pow) and a factor 2 of margin. Directional lights: d is infinite.
double positionExplainedBound(const scenes::Scene& scene, const FramePair& f, int x, int y, double budget,
                              double* conditioning) {
    const glm::dvec3 p(pixel(f.trace, "P", x, y));
    const double dP = glm::length(glm::dvec3(pixel(f.raster, "P", x, y)) - p);
    const scenes::Material& m = scene.objects.at(static_cast<std::size_t>(f.trace.at("objectID", x, y))).material;
    const double k = std::max(largest(m.diffuse), largest(m.specular));
    const glm::dvec3 toEye = -p / glm::length(p);
    double sum = 0.0;
    *conditioning = 0.0;
    for (const scenes::Light& light : scene.lights) {
        glm::dvec3 toLight(light.direction);
        double d = std::numeric_limits<double>::infinity(), atten = 1.0;
        if (light.type != scenes::LightType::directional) {
            const glm::dvec3 offset = glm::dvec3(light.position) - p;
            d = glm::length(offset);
            toLight = offset / d;
            const glm::dvec3 c(light.attenuation);
            if (light.isAttenuated()) atten = 1.0 / (c.x + c.y * d + c.z * d * d);
        }
        const double kappa = dP / std::min(d, glm::length(p));
        const double half = std::max(glm::length(toLight + toEye), 1e-3);
        *conditioning = std::max(*conditioning, kappa);
        sum += largest(light.color) * atten * k * (3.0 + 2.0 * m.shininess / half) * kappa;
    }
    return budget + 2.0 * sum;
}

// The largest eye-space coordinate of the scene's meshes: GL's interpolated P is
// accurate relative to the triangles it interpolates across, not to P itself.
double eyeExtent(const scenes::Scene& scene) {
    double extent = 0.0;
    for (const scenes::Object& object : scene.objects) {
        const glm::dmat4 modelView = glm::dmat4(scene.camera.view) * glm::dmat4(object.model);
        for (glm::vec3 v : object.mesh.positions) {
            const glm::dvec4 e = modelView * glm::dvec4(glm::dvec3(v), 1.0);
            extent = std::max({extent, std::abs(e.x), std::abs(e.y), std::abs(e.z)});
        }
    }
    return extent;
}

// c0 = 0 lights (inverse square) very near a square, and GL interpolating P across a
// huge floor seen from 1e-3 above it: Phong's implementation error is explained, pixel
// by pixel, by the difference of the two engines' surface points and the formula's
// conditioning (positionExplainedBound), and that difference is a float rounding of
// the coordinates GL interpolates (at most 1e-6 of the scene's eye-space extent, 16 ε).
// Flat and Gouraud shade at the vertices, where both engines have the same points: their
// error is within the budget taken at the radiance the image reaches (with c0 = 0,
// Scene::lightingScale has no bound to give).
TEST(StressExceptions, PositionConditionedScenesAreExplainedByTheirSurfacePoints) {
    for (const char* name : {"exceptions/inverse-square-near-surface.scene", "exceptions/near-plane-large-floor.scene"}) {
        const scenes::Scene scene = scenes::parseSceneFile(kStress / name);
        const double base = shading::implementationErrorBudget(scene.maxShininess(), scene.lightingScale());
        const double extent = eyeExtent(scene);
        for (scenes::ShadingMode mode : kModes) {
            const FramePair f = render(scene, mode);
            const double peakBudget = shading::implementationErrorBudget(scene.maxShininess(), peakRadiance(f.trace));
            double worst = 0.0, worstShare = 0.0, worstDp = 0.0, worstKappa = 0.0;
            int pixels = 0, outsideBudget = 0;
            for (int y = 0; y < f.trace.height(); ++y) {
                for (int x = 0; x < f.trace.width(); ++x) {
                    if (!interior(f, x, y)) continue;
                    ++pixels;
                    const double error = colorError(f, x, y);
                    worst = std::max(worst, error);
                    if (error > base) ++outsideBudget;
                    if (mode != kPhong) {
                        worstShare = std::max(worstShare, error / peakBudget);
                        continue;
                    }
                    double kappa = 0.0;
                    const double bound = positionExplainedBound(scene, f, x, y, base, &kappa);
                    const double dP = glm::length(glm::dvec3(pixel(f.raster, "P", x, y)) - glm::dvec3(pixel(f.trace, "P", x, y)));
                    worstShare = std::max(worstShare, error / bound);
                    worstDp = std::max(worstDp, dP);
                    worstKappa = std::max(worstKappa, kappa);
                    EXPECT_LE(error, bound) << name << " at (" << x << ", " << y << "): |dP| = " << dP;
                    EXPECT_LE(dP, 1e-6 * extent) << name << " at (" << x << ", " << y << ")";
                }
            }
            if (mode != kPhong) {
                EXPECT_LE(worstShare, 1.0) << name << " " << scenes::toString(mode);
            }
            EXPECT_GT(pixels, 100) << name << " " << scenes::toString(mode);
            std::printf("[ measured ] %-44s %-7s interior max %.3g (%d of %d px over the budget %.3g); "
                        "largest share of its own bound %.3f; max |dP| %.3g, max |dP|/min(d, |P|) %.3g\n",
                        name, std::string(scenes::toString(mode)).c_str(), worst, outsideBudget, pixels, base, worstShare,
                        worstDp, worstKappa);
        }
    }
}

// Cancelling vertex normals: away from the fold (eye-space x = 0, the middle column) the
// normal is +x or -x exactly in both engines and the images agree within the budget; on
// the fold each engine's normal is either the face normal (its interpolated normal was
// exactly 0) or a sign of a rounding-sized vector, all finite.
TEST(StressExceptions, CancellingNormalsDifferOnlyOnTheFold) {
    const scenes::Scene scene = scenes::parseSceneFile(kStress / "exceptions/cancelling-normals.scene");
    const double budget = shading::implementationErrorBudget(scene.maxShininess(), scene.lightingScale());
    for (scenes::ShadingMode mode : kModes) {
        const FramePair f = render(scene, mode);
        int onFold = 0, pixels = 0;
        double worstOff = 0.0, worstOn = 0.0;
        for (int y = 0; y < f.trace.height(); ++y) {
            for (int x = 0; x < f.trace.width(); ++x) {
                if (!interior(f, x, y)) continue;
                ++pixels;
                const double error = colorError(f, x, y);
                const bool fold = std::abs(f.trace.at("P.X", x, y)) < 1e-6f;
                if (!fold) {
                    worstOff = std::max(worstOff, error);
                    EXPECT_LE(error, budget) << scenes::toString(mode) << " at (" << x << ", " << y << ")";
                    continue;
                }
                ++onFold;
                worstOn = std::max(worstOn, error);
                if (mode == scenes::ShadingMode::flat) continue;  // flat: the provoking vertex's normal
                for (const image::Frame* frame : {&f.raster, &f.trace}) {
                    const glm::vec3 n = pixel(*frame, "N", x, y);
                    const bool face = glm::length(n - glm::vec3(0.0f, 0.0f, 1.0f)) < 1e-6f;
                    const bool side = std::abs(std::abs(n.x) - 1.0f) < 1e-6f && n.y == 0.0f && n.z == 0.0f;
                    EXPECT_TRUE(face || side) << scenes::toString(mode) << " at (" << x << ", " << y << "): N = ("
                                              << n.x << ", " << n.y << ", " << n.z << ")";
                }
            }
        }
        EXPECT_LE(onFold, f.trace.height()) << "the fold is one column";
        EXPECT_GT(pixels, 1000);
        std::printf("[ measured ] cancelling-normals %-7s interior max %.3g off the fold (budget %.3g), %.3g on it "
                    "(%d px)\n",
                    std::string(scenes::toString(mode)).c_str(), worstOff, budget, worstOn, onFold);
    }
}

std::string testName(const ::testing::TestParamInfo<std::string>& info) {
    std::string name = info.param.substr(0, info.param.size() - std::string(".scene").size());
    for (char& c : name) {
        if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
    }
    return name;
}

INSTANTIATE_TEST_SUITE_P(Catalog, StressScene, ::testing::ValuesIn(stressScenes()), testName);

}  // namespace
