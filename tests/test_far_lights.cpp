// Lights from 1e-30 to float's largest value, and directional lights of every length the
// parser takes (issue 14): every ray the tracer builds is one Embree takes
// (raytrace/ray_check.h: Debian's Embree aborts on any other), both engines stay finite
// with shadows and mirror rays on, and a light beyond float's range shades as the
// directional light along its direction (docs/PRECISION.md, section 8).
#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "image/aov.h"
#include "image/frame.h"
#include "raster/raster_renderer.h"
#include "raytrace/lights.h"
#include "raytrace/ray_check.h"
#include "raytrace/tracer.h"
#include "scenes/parser.h"
#include "shading/precision_budget.h"

namespace {

using namespace shadecheck;
using raytrace::TraceLight;
using raytrace::TraceShading;

constexpr float largestFloat = std::numeric_limits<float>::max();
constexpr float infinity = std::numeric_limits<float>::infinity();

// A float as scene text: %.17g of its double value reads back as exactly that float
// (a double holds every float), and never above FLT_MAX, which the parser refuses.
std::string number(float value) {
    char text[40];
    std::snprintf(text, sizeof text, "%.17g", static_cast<double>(value));
    return text;
}

std::string triple(glm::vec3 v) { return number(v.x) + " " + number(v.y) + " " + number(v.z); }

// ---------------------------------------------------------------------------------
// The check itself.

TEST(RayCheck, AcceptsWhatEmbreeTakesAndNothingElse) {
    const glm::vec3 o(0.0f), d(0.0f, 0.0f, -1.0f);
    const float edge = raytrace::largestRayCoordinate;
    const float past = std::nextafter(edge, infinity);
    const float nan = std::numeric_limits<float>::quiet_NaN();
    EXPECT_TRUE(raytrace::isValidRay(o, d, 0.0f, infinity));
    EXPECT_TRUE(raytrace::isValidRay(glm::vec3(-edge, edge, 0.0f), glm::vec3(edge, 0.0f, -edge), 0.0f, 0.0f));
    EXPECT_TRUE(raytrace::isValidRay(o, glm::vec3(0.0f), 0.0f, 1.0f));  // a light at the origin: nothing between
    EXPECT_FALSE(raytrace::isValidRay(glm::vec3(past, 0.0f, 0.0f), d, 0.0f, 1.0f));
    EXPECT_FALSE(raytrace::isValidRay(o, glm::vec3(0.0f, -past, 0.0f), 0.0f, 1.0f));
    EXPECT_FALSE(raytrace::isValidRay(o, glm::vec3(0.0f, 0.0f, infinity), 0.0f, 1.0f));
    EXPECT_FALSE(raytrace::isValidRay(glm::vec3(nan, 0.0f, 0.0f), d, 0.0f, 1.0f));
    EXPECT_FALSE(raytrace::isValidRay(o, d, 1.0f, 0.5f));
    EXPECT_FALSE(raytrace::isValidRay(o, d, -1.0f, 1.0f));
    EXPECT_FALSE(raytrace::isValidRay(o, d, 0.0f, nan));
    EXPECT_FALSE(raytrace::isValidRay(o, d, nan, 1.0f));
    EXPECT_EQ(raytrace::describeRay(3, o, glm::vec3(1e19f, 0.0f, 0.0f), 0.0f, 1.0f),
              "lane 3: origin (0, 0, 0) direction (9.99999998e+18, 0, 0) tnear 0 tfar 1: direction not finite or "
              "beyond 1.84400002e+18");
}

// What RAYTRACE_CHECK_RAYS16 runs (in Debug and sanitizer builds): an invalid active
// lane aborts with its operands; inactive lanes are not Embree's business.
TEST(RayCheckDeathTest, AnInvalidActiveLaneAbortsWithItsOperands) {
    GTEST_FLAG_SET(death_test_style, "threadsafe");
    alignas(64) RTCRay16 rays{};
    alignas(64) int valid[16];
    for (int i = 0; i < 16; ++i) {
        rays.dir_z[i] = -1.0f;
        rays.tfar[i] = infinity;
        valid[i] = -1;
    }
    valid[7] = 0;
    rays.dir_x[7] = 1e19f;  // inactive: ignored
    raytrace::detail::checkRays16(valid, rays, "rtcOccluded16", __FILE__, __LINE__);
    rays.org_y[5] = 2e18f;
    EXPECT_DEATH(raytrace::detail::checkRays16(valid, rays, "rtcOccluded16", __FILE__, __LINE__),
                 "ray check failed before rtcOccluded16: lane 5: origin \\(0, 1.99999997e\\+18, 0\\) direction "
                 "\\(0, 0, -1\\) tnear 0 tfar inf: origin not finite or beyond");
}

// ---------------------------------------------------------------------------------
// Shadow segments towards lights at every distance, from origins across Embree's range.

const float kDistances[] = {1e-30f, 1e-18f, 1e-6f, 1.0f, 1e6f, 1e18f, 1.9e18f, 1e19f,
                            1e30f,  1e37f,  1e38f, 3e38f, largestFloat};

TEST(ShadowSegment, IsAValidRayEndingAtTheLightOrDirectionalBeyondFloatRange) {
    const glm::vec3 origins[] = {{0.0f, 0.0f, -3.0f}, {0.25f, -0.3f, -2.9f}, {1e18f, -1.8e18f, 5e17f},
                                 {-raytrace::largestRayCoordinate, 0.0f, raytrace::largestRayCoordinate}};
    const glm::vec3 sides[] = {{1.0f, 0.5f, 1.0f}, {-1.0f, -0.5f, -1.0f}, {0.0f, 0.0f, -1.0f}, {-1.0f, 1.0f, 0.0f}};
    int far = 0, beyond = 0;
    for (TraceLight::Kind kind : {TraceLight::Kind::point, TraceLight::Kind::attenuatedPoint, TraceLight::Kind::spot}) {
        for (float distance : kDistances) {
            for (glm::vec3 side : sides) {
                for (glm::vec3 origin : origins) {
                    TraceLight light;
                    light.kind = kind;
                    light.position = distance * side;
                    const raytrace::ShadowSegment s = raytrace::shadowSegment(light, origin);
                    const std::string what = "light at " + triple(light.position) + " from " + triple(origin);
                    ASSERT_TRUE(raytrace::isValidRay(origin, s.direction, 0.0f, s.tfar))
                        << what << ": " << raytrace::describeRay(0, origin, s.direction, 0.0f, s.tfar);
                    const glm::dvec3 offset = glm::dvec3(light.position) - glm::dvec3(origin);
                    const double length = glm::length(offset);
                    const glm::vec3 floatOffset = light.position - origin;
                    if (std::max({std::abs(floatOffset.x), std::abs(floatOffset.y), std::abs(floatOffset.z)}) <=
                        raytrace::largestRayCoordinate) {
                        // Within Embree's range the segment is the offset itself, as before.
                        EXPECT_EQ(s.tfar, 1.0f) << what;
                        EXPECT_EQ(s.direction, floatOffset) << what;
                        continue;
                    }
                    ++far;
                    // Beyond it, the unit direction of the offset, found in double.
                    EXPECT_LT(glm::length(glm::dvec3(s.direction) - offset / length), 1e-7) << what;
                    if (length > largestFloat) {
                        ++beyond;
                        EXPECT_EQ(s.tfar, infinity) << what;
                    } else {
                        EXPECT_NEAR(s.tfar / length, 1.0, 1e-7) << what;  // the segment ends at the light
                    }
                }
            }
        }
    }
    EXPECT_GT(far, 100);
    EXPECT_GT(beyond, 20);
}

TEST(ShadowSegment, ADirectionalLightIsAtInfinity) {
    TraceLight light;
    light.kind = TraceLight::Kind::directional;
    light.direction = glm::normalize(glm::vec3(1.0f, 0.5f, 1.0f));
    const raytrace::ShadowSegment s = raytrace::shadowSegment(light, glm::vec3(3e17f, 0.0f, -1.0f));
    EXPECT_EQ(s.direction, light.direction);
    EXPECT_EQ(s.tfar, infinity);
}

// ---------------------------------------------------------------------------------
// Whole scenes: a wall (the plane x + z = 0, facing the camera at 45 degrees) and a
// ball in front of it that shadows it, lit by one light, with shadows on and (hw3)
// mirror rays; the light about m from the wall's point at the origin (m its largest
// coordinate), in front of the wall, behind it, or in its plane. At m = 1e-30 it is
// that close to a surface point in eye space too: the camera's translation leaves x
// and y alone.

enum class Kind { point, attenuatedPoint, spot, directional, homogeneous };

struct FarLight {
    scenes::Dialect dialect;
    Kind kind;
    // The light at magnitude * u, so its largest coordinate is the magnitude and its
    // distance 1.5 times it; a directional light's vector has length magnitude.
    float magnitude;
    int side;  // u: 0 in front of the wall, 1 behind it, 2 in its plane
};

const glm::vec3 kSides[] = {{1.0f, 0.5f, 1.0f}, {-1.0f, -0.5f, -1.0f}, {1.0f, 0.5f, -1.0f}};  // |u| = 1.5

// The wall's objectID: it is declared first.
constexpr float kWall = 0.0f;

std::string lightLine(const FarLight& c) {
    const glm::vec3 u = kSides[c.side];
    const bool hw2 = c.dialect == scenes::Dialect::hw2;
    const std::string color = hw2 ? "1 1 1 1" : "1 1 1";
    const std::string at = triple(c.magnitude * u);
    switch (c.kind) {
    case Kind::point: return (hw2 ? "light " + at + " 1 " : "point " + at + " ") + color;
    case Kind::attenuatedPoint: return "attenuation 0 1 0\npoint " + at + " " + color;
    case Kind::spot: return "spot " + at + " " + triple(-u) + " 30 2 1 1 1";
    case Kind::directional: {
        const std::string vector = triple(c.magnitude / 1.5f * u);
        return (hw2 ? "light " + vector + " 0 " : "directional " + vector + " ") + color;
    }
    case Kind::homogeneous:  // hw2's x y z w with a tiny w: the point (x y z) / w
        return "light " + triple(u) + " " + number(1.0f / c.magnitude) + " " + color;
    }
    return "";
}

std::string sceneText(scenes::Dialect dialect, const std::string& light) {
    if (dialect == scenes::Dialect::hw3) {
        return "size 24 18\ncamera 0 0 3  0 0 0  0 1 0  45\nambient 0.1 0.1 0.1\ndiffuse 0.6 0.6 0.6\n"
               "specular 0.3 0.3 0.3\nshininess 20\n"
               "vertex -1 -1 1\nvertex 1 -1 -1\nvertex 1 1 -1\nvertex -1 1 1\ntri 0 1 2\ntri 0 2 3\n"
               "sphere 0.35 0 0.35 0.2\n" + light + "\n";
    }
    return "dialect hw2\nsize 24 18\ncamera 0 0 3  0 0 0  0 1 0  45\nshadows on\nambient 0.1 0.1 0.1 1\n"
           "diffuse 0.6 0.6 0.6 1\nspecular 0.3 0.3 0.3 1\nshininess 20\n"
           "pushTransform\nrotate 0 1 0 45\ntranslate 0 0 -0.01\nscale 2 2 0.02\ncube 1\npopTransform\n"
           "pushTransform\ntranslate 0.35 0 0.35\nsphere 0.2\npopTransform\n" + light + "\n";
}

scenes::Scene parse(const std::string& text) { return scenes::parseSceneText(text, "far-light.scene", ".", {}); }

image::Frame trace(const scenes::Scene& scene, TraceShading shading, raytrace::TraceStats* stats = nullptr) {
    raytrace::TraceOptions options;
    options.shading = shading;
    return raytrace::trace(scene, options, stats);  // every effect the scene calls for
}

// How many values of all layers are NaN or infinite, and the first.
std::string nonFinite(const image::Frame& frame) {
    std::size_t count = 0;
    std::string first;
    for (const std::string& name : frame.channelNames()) {
        const std::span<const float> values = frame.channel(name);
        for (std::size_t i = 0; i < values.size(); ++i) {
            if (!std::isfinite(values[i]) && count++ == 0) first = name + " = " + std::to_string(values[i]);
        }
    }
    return count == 0 ? "" : std::to_string(count) + " values, the first " + first;
}

raster::RasterRenderer& rasterizer() {
    static raster::RasterRenderer instance;  // one GL context for the process
    return instance;
}

std::string caseName(const ::testing::TestParamInfo<FarLight>& info) {
    static const char* kinds[] = {"point", "attenuated", "spot", "directional", "homogeneous"};
    static const char* sides[] = {"front", "behind", "inplane"};
    char magnitude[32];
    std::snprintf(magnitude, sizeof magnitude, "%.3g", static_cast<double>(info.param.magnitude));
    std::string name = std::string(info.param.dialect == scenes::Dialect::hw2 ? "hw2_" : "hw3_") +
                       kinds[static_cast<int>(info.param.kind)] + "_" + sides[info.param.side] + "_" + magnitude;
    for (char& c : name) {
        if (c == '-') c = 'm';  // 1e-06 and 1e+06 apart
        else if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
    }
    return name;
}

std::vector<FarLight> everyFarLight() {
    std::vector<FarLight> cases;
    for (scenes::Dialect dialect : {scenes::Dialect::hw2, scenes::Dialect::hw3}) {
        for (int side = 0; side < 3; ++side) {
            for (float m : kDistances) {
                cases.push_back({dialect, Kind::point, m, side});
                cases.push_back({dialect, Kind::spot, m, side});
                if (dialect == scenes::Dialect::hw3) cases.push_back({dialect, Kind::attenuatedPoint, m, side});
            }
            // The parser takes directions of length 1e-18 to 1e18 (scenes/float_checks.h).
            for (float m : {1.01e-18f, 1e-6f, 1.0f, 0.99e18f}) cases.push_back({dialect, Kind::directional, m, side});
            if (dialect == scenes::Dialect::hw2) {
                // w down to a denormal: points from 1e19 to 3e38 away.
                for (float m : {1e19f, 1e20f, 1e30f, 3e38f}) cases.push_back({dialect, Kind::homogeneous, m, side});
            }
        }
    }
    return cases;
}

class FarLights : public ::testing::TestWithParam<FarLight> {};

// Without valid rays Debian's Embree aborts the process here (exit 134). Each mode, each
// engine: every layer finite; the shadow and mirror rays were cast; a light in front of
// the wall, from distance 1 out, lights it and the ball shadows part of it.
TEST_P(FarLights, BothEnginesTraceAndShadeThemFinitely) {
    const FarLight& c = GetParam();
    const std::string text = sceneText(c.dialect, lightLine(c));
    const scenes::Scene scene = parse(text);
    ASSERT_EQ(scene.lights.size(), 1u);
    ASSERT_TRUE(scene.effects.shadows);
    if (c.magnitude == largestFloat && c.kind != Kind::directional && c.kind != Kind::homogeneous) {
        ASSERT_EQ(std::abs(scene.lights[0].position.x), largestFloat) << "the case is float's largest value";
    }
    for (TraceShading shading : {TraceShading::flat, TraceShading::gouraud, TraceShading::phong, TraceShading::exact}) {
        raytrace::TraceStats stats;
        const image::Frame frame = trace(scene, shading, &stats);
        const std::string mode(raytrace::toString(shading));
        EXPECT_EQ(nonFinite(frame), "") << mode << "\n" << text;
        EXPECT_GT(stats.shadowRays, 0u) << mode;
        if (c.dialect == scenes::Dialect::hw3) {
            EXPECT_GT(stats.reflectionRays, 0u) << mode;
        }
        int lit = 0, shadowed = 0;
        double brightest = 0.0;
        for (int y = 0; y < frame.height(); ++y) {
            for (int x = 0; x < frame.width(); ++x) {
                if (frame.at(image::aov::objectId, x, y) != kWall) continue;
                const float diffuse = frame.at("diffuse.R", x, y);
                (diffuse > 0.0f ? lit : shadowed) += 1;
                brightest = std::max(brightest, static_cast<double>(diffuse));
            }
        }
        if (c.kind == Kind::attenuatedPoint) {
            // 1/d: a light beyond 1 adds at most about 1/m.
            if (c.magnitude >= 1.0f) {
                EXPECT_LE(brightest, 2.0 / c.magnitude) << mode;
            }
        } else if (c.side == 0 && c.magnitude >= (c.kind == Kind::spot ? 1e6f : 1.0f)) {
            // (A spot of 30 degrees lights all of the wall only from afar.)
            EXPECT_GT(lit, 20) << mode;
            EXPECT_GT(shadowed, 2) << mode << ": the ball's shadow";
        }
    }
    for (scenes::ShadingMode mode : {scenes::ShadingMode::flat, scenes::ShadingMode::gouraud, scenes::ShadingMode::phong}) {
        EXPECT_EQ(nonFinite(rasterizer().render(scene, mode)), "") << "raster " << scenes::toString(mode);
    }
}

INSTANTIATE_TEST_SUITE_P(EveryDistance, FarLights, ::testing::ValuesIn(everyFarLight()), caseName);

// ---------------------------------------------------------------------------------
// A light beyond float's range against the directional light along its direction.

// The largest |a - b| over the layers that carry light (color, diffuse, specular), and
// whether every other layer (coverage, ambient, N, P, Z, ids) has the same bits.
struct Difference {
    double lit = 0.0;
    std::string litWhere;
    std::string otherWhere;  // "" if the same bits
};

Difference compareFrames(const image::Frame& a, const image::Frame& b) {
    Difference d;
    for (const std::string& name : a.channelNames()) {
        const bool lit = name == "R" || name == "G" || name == "B" || name.starts_with("diffuse.") ||
                         name.starts_with("specular.");
        const std::span<const float> x = a.channel(name), y = b.channel(name);
        for (std::size_t i = 0; i < x.size(); ++i) {
            const std::string where = name + " at pixel " + std::to_string(i) + ": " + number(x[i]) + " vs " + number(y[i]);
            if (!lit && std::bit_cast<std::uint32_t>(x[i]) != std::bit_cast<std::uint32_t>(y[i])) {
                if (d.otherWhere.empty()) d.otherWhere = where;
                continue;
            }
            const double e = std::abs(double(x[i]) - double(y[i]));
            if (lit && !(e <= d.lit)) {
                d.lit = std::isnan(e) ? infinity : e;
                d.litWhere = where;
            }
        }
    }
    return d;
}

class BeyondFloatRange : public ::testing::TestWithParam<FarLight> {};

// Beyond float's range (distance > FLT_MAX) the shading formula sees the light along
// the offset scaled by 1e-20, and the shadow ray is the directional one (tfar = inf):
// against `directional u` the same shadows, and lit values apart only by the rounding of
// L (pointLight's toLight is within 8 eps, docs/PRECISION.md 7.5), which the lobe's
// s amplifies: inside the implementation-error budget at the scene's shininess and
// scale, the bound verify holds the two engines to for the same kind of difference
// (measured: at most 1.5e-6 of 2e-5). A shadow in one frame and not the other is 0.3.
TEST_P(BeyondFloatRange, ShadesAsTheDirectionalLightAlongItsDirection) {
    const FarLight& c = GetParam();
    const FarLight directional{c.dialect, Kind::directional, 1.0f, c.side};
    const scenes::Scene far = parse(sceneText(c.dialect, lightLine(c)));
    const scenes::Scene reference = parse(sceneText(c.dialect, lightLine(directional)));
    ASSERT_GT(glm::length(glm::dvec3(far.lights[0].position)), double(largestFloat)) << "beyond float's range";
    const double budget = shading::implementationErrorBudget(far.maxShininess(), far.lightingScale());
    for (TraceShading shading : {TraceShading::flat, TraceShading::gouraud, TraceShading::phong, TraceShading::exact}) {
        const Difference d = compareFrames(trace(far, shading), trace(reference, shading));
        EXPECT_LE(d.lit, budget) << raytrace::toString(shading) << ": " << d.litWhere;
        EXPECT_EQ(d.otherWhere, "") << raytrace::toString(shading);
    }
    for (scenes::ShadingMode mode : {scenes::ShadingMode::flat, scenes::ShadingMode::gouraud, scenes::ShadingMode::phong}) {
        const Difference d = compareFrames(rasterizer().render(far, mode), rasterizer().render(reference, mode));
        EXPECT_LE(d.lit, budget) << "raster " << scenes::toString(mode) << ": " << d.litWhere;
        EXPECT_EQ(d.otherWhere, "") << "raster " << scenes::toString(mode);
    }
}

std::vector<FarLight> beyondFloatRange() {
    std::vector<FarLight> cases;
    for (scenes::Dialect dialect : {scenes::Dialect::hw2, scenes::Dialect::hw3}) {
        for (int side = 0; side < 3; ++side) {
            for (float m : {3e38f, largestFloat}) {
                cases.push_back({dialect, Kind::point, m, side});
                cases.push_back({dialect, Kind::spot, m, side});
            }
            if (dialect == scenes::Dialect::hw2) cases.push_back({dialect, Kind::homogeneous, 3e38f, side});
        }
    }
    return cases;
}

INSTANTIATE_TEST_SUITE_P(Lights, BeyondFloatRange, ::testing::ValuesIn(beyondFloatRange()), caseName);

// ---------------------------------------------------------------------------------
// Geometry beyond Embree's range: it leaves such triangles out of its BVH, so they must
// not set how far secondary rays start off the surfaces it does hold (EyeScene's
// rayOffset: 1e-4 of their extent). A vertex at 1e30 made that 1e26, and every shadow
// ray's origin invalid. The tracer's frame is the same with and without the far
// triangle (the raster draws it: the engines differ there, and this test does not ask).
TEST(FarGeometry, AVertexBeyondEmbreesRangeDoesNotMoveTheRays) {
    const std::string square = "size 24 18\ncamera 0 0 3  0 0 0  0 1 0  45\nambient 0.1 0.1 0.1\n"
                               "diffuse 0.6 0.6 0.6\nspecular 0.3 0.3 0.3\nshininess 20\npoint 1 1 2  1 1 1\n"
                               "vertex -1 -1 0\nvertex +1 -1 0\nvertex +1 +1 0\nvertex -1 +1 0\n"
                               "vertex 1e30 5 -2\nvertex 1e30 6 -2\ntri 0 1 2\ntri 0 2 3\n"
                               "sphere 0.2 0.2 0.3 0.2\n";
    const scenes::Scene without = parse(square);
    const scenes::Scene with = parse(square + "tri 0 4 5\n");
    for (TraceShading shading : {TraceShading::phong, TraceShading::exact}) {
        raytrace::TraceStats stats;
        const image::Frame a = trace(with, shading, &stats);
        const Difference d = compareFrames(a, trace(without, shading));
        EXPECT_EQ(d.lit, 0.0) << raytrace::toString(shading) << ": " << d.litWhere;
        EXPECT_EQ(d.otherWhere, "") << raytrace::toString(shading);
        EXPECT_GT(stats.shadowRays, 0u);
        EXPECT_GT(stats.reflectionRays, 0u);
    }
}

}  // namespace
