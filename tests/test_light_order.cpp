// The one order in which both engines sum a scene's lights (scenes/light_order.h):
// the definition, the rasterizer's packing and loops against it, and the tracer's sum,
// scalar and packet, against a sum taken light by light in that order, bit for bit.
#include <gtest/gtest.h>

#include <bit>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "raster/uniform_layout.h"
#include "raytrace/lights.h"
#include "raytrace/shade.h"
#include "raytrace/surface.h"
#include "scenes/light_order.h"
#include "scenes/parser.h"
#include "support/same_bits.h"

namespace {

using shadecheck::test_support::sameBits;

using namespace shadecheck;
using raytrace::packetLanes;
using raytrace::TraceLight;

std::string sourceText(const char* path) {
    std::ifstream in(std::filesystem::path(SHADECHECK_SOURCE_DIR) / path);
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
}

// Every kind, interleaved, with attenuation: point, spot, directional, point,
// directional, spot, point.
const char* const kMixedScene = R"(size 8 8
camera 0 0 3  0 0 0  0 1 0  45
attenuation 1 0.2 0.05
point -1 2 1   0.5 0.4 0.3
spot 0 3 -2  0 -1 0  40 6  0.9 0.8 0.7
directional 0.3 0.5 0.8   0.2 0.3 0.4
attenuation 1 0 0
point 2 -1 -1   0.6 0.6 0.2
directional -0.5 0.1 0.4   0.3 0.1 0.5
spot -2 0 1  1 0 -1  25 0  0.4 0.7 0.2
point 1e20 -3e20 1e20   0.3 0.3 0.3
sphere 0 0 0 1
)";

// The issue's case: two point lights, then a directional one; a shader summing kind by
// kind adds the directional first.
const char* const kPointPointDirectional = R"(size 8 8
camera 0 0 3  0 0 0  0 1 0  45
point -1 2 1   0.5 0.4 0.3
point 2 -1 -1   0.6 0.6 0.2
directional 0.3 0.5 0.8   0.7 0.6 0.5
sphere 0 0 0 1
)";

scenes::Scene parse(const char* text) { return scenes::parseSceneText(text, "lights.scene", ".", {}); }

TEST(LightOrder, IsEachKindInTurnEachInSceneOrder) {
    const scenes::Scene scene = parse(kMixedScene);
    const std::vector<std::size_t> expected = {2, 4, 0, 3, 6, 1, 5};  // directional, point, spot
    EXPECT_EQ(scenes::lightSumOrder(scene.lights), expected);
    EXPECT_TRUE(scenes::lightSumOrder({}).empty());
}

// The shader's loops run over the kinds in lightSumKinds' order (lighting.glsl is GLSL
// only: its loops can be checked only as text).
TEST(LightOrder, TheShadersLoopsRunOverTheKindsInTheDefinedOrder) {
    const std::string lighting = sourceText("raster/shaders/lighting.glsl");
    std::size_t previous = 0;
    for (scenes::LightType kind : scenes::lightSumKinds) {
        const std::string loop = kind == scenes::LightType::directional ? "#if DIRECTIONAL_LIGHTS > 0"
                                 : kind == scenes::LightType::point     ? "#if POINT_LIGHTS > 0"
                                                                        : "#if SPOT_LIGHTS > 0";
        const std::size_t at = lighting.find(loop);
        ASSERT_NE(at, std::string::npos) << loop;
        EXPECT_GT(at, previous) << loop << " comes after the kinds before it";
        previous = at;
    }
}

// The tracer's lights are the rasterizer's uniform arrays one after another.
TEST(LightOrder, TheTracerTakesTheLightsInTheOrderTheRasterizerPacksThem) {
    const scenes::Scene scene = parse(kMixedScene);
    const std::vector<TraceLight> traced = raytrace::prepareLights(scene.lights, scene.effects);
    const raster::LightUniforms packed = raster::lightUniforms(scene);
    ASSERT_EQ(traced.size(), packed.directional.size() + packed.point.size() + packed.spot.size());
    std::size_t next = 0;
    for (const raster::DirectionalLightUniforms& u : packed.directional) {
        const TraceLight& t = traced[next++];
        EXPECT_EQ(t.kind, TraceLight::Kind::directional) << next - 1;
        EXPECT_EQ(t.direction, u.direction) << next - 1;
        EXPECT_EQ(t.color, u.color) << next - 1;
    }
    for (const raster::PointLightUniforms& u : packed.point) {
        const TraceLight& t = traced[next++];
        EXPECT_TRUE(t.kind == TraceLight::Kind::point || t.kind == TraceLight::Kind::attenuatedPoint) << next - 1;
        EXPECT_EQ(t.position, u.position) << next - 1;
        EXPECT_EQ(t.color, u.color) << next - 1;
    }
    for (const raster::SpotLightUniforms& u : packed.spot) {
        const TraceLight& t = traced[next++];
        EXPECT_EQ(t.position, u.position) << next - 1;
        EXPECT_EQ(t.direction, u.direction) << next - 1;
        EXPECT_EQ(t.color, u.color) << next - 1;
        EXPECT_EQ(t.cosCutoff, u.cosCutoff) << next - 1;
    }
}

glm::vec3 unitVector(std::mt19937& rng) {
    std::normal_distribution<float> normal;
    const glm::vec3 v(normal(rng), normal(rng), normal(rng));
    return glm::length(v) > 1e-3f ? glm::normalize(v) : glm::vec3(0.0f, 0.0f, 1.0f);
}

struct Terms {
    glm::vec3 diffuse{0.0f};
    glm::vec3 specular{0.0f};
};

// The tracer's terms at one point, for the given lights (phong: at the point itself).
Terms termsAt(const raytrace::SurfacePoint& p, const std::vector<TraceLight>& lights) {
    const raytrace::Shade s = raytrace::shade(p, lights, nullptr, raytrace::TraceShading::phong);
    return {s.diffuse, s.specular};
}

// The sum light by light in `order` (indices into scene.lights): each light's terms
// alone (one light's sum is its terms: 0 + t = t), added as the formula's addTerms adds
// (part by part, limited: shading/blinn_phong.glsl; the formula's C++ compile lives in
// raytrace's shade.cpp alone, so its limit is taken from there).
Terms sumInOrder(const raytrace::SurfacePoint& p, const std::vector<raytrace::TraceLight>& single,
                 const std::vector<std::size_t>& order) {
    Terms total;
    for (std::size_t i : order) {
        const Terms t = termsAt(p, {single[i]});
        total.diffuse = raytrace::limitRadiance(total.diffuse + t.diffuse);
        total.specular = raytrace::limitRadiance(total.specular + t.specular);
    }
    return total;
}

// 100,000 random points (16 to a packet) on random materials: the tracer's sum over
// all the lights, scalar and packet, has the bits of the sum in the defined order.
// The sum in scene order differs in its bits at a good part of them, so a tracer that
// summed in scene order (as it did) fails here.
void expectTheDefinedOrdersSum(const char* text, double* sceneOrderShare) {
    const scenes::Scene scene = parse(text);
    const std::vector<TraceLight> lights = raytrace::prepareLights(scene.lights, scene.effects);
    std::vector<TraceLight> single;  // each scene light as the tracer prepares it alone
    for (const scenes::Light& light : scene.lights) {
        single.push_back(raytrace::prepareLights({light}, scene.effects).at(0));
    }
    const std::vector<std::size_t> defined = scenes::lightSumOrder(scene.lights);
    std::vector<std::size_t> sceneOrder(scene.lights.size());
    for (std::size_t i = 0; i < sceneOrder.size(); ++i) sceneOrder[i] = i;

    std::mt19937 rng(20261221u);
    std::uniform_real_distribution<float> unit(0.0f, 1.0f);
    std::vector<raytrace::EyeObject> objects(packetLanes);
    std::vector<raytrace::SurfacePoint> points(packetLanes);
    int differ = 0, count = 0;
    for (int packet = 0; packet < 100000 / packetLanes; ++packet) {
        raytrace::SurfacePacket lanes;
        for (int i = 0; i < packetLanes; ++i) {
            scenes::Material& m = objects[static_cast<std::size_t>(i)].material;
            m.diffuse = glm::vec3(unit(rng), unit(rng), unit(rng));
            m.specular = glm::vec3(unit(rng), unit(rng), unit(rng));
            m.shininess = 1.0f + 200.0f * unit(rng);
            raytrace::SurfacePoint& p = points[static_cast<std::size_t>(i)];
            p.object = &objects[static_cast<std::size_t>(i)];
            p.position = glm::vec3(unit(rng) * 4.0f - 2.0f, unit(rng) * 4.0f - 2.0f, -1.0f - unit(rng) * 5.0f);
            p.normal = unitVector(rng);
            p.geometricNormal = p.normal;
            lanes.set(i, p);
        }
        raytrace::ShadePacket shades;
        raytrace::shadePacketAtHits(lanes, lights, nullptr, shades);
        for (int i = 0; i < packetLanes; ++i) {
            const raytrace::SurfacePoint& p = points[static_cast<std::size_t>(i)];
            const Terms scalar = termsAt(p, lights);
            const Terms expected = sumInOrder(p, single, defined);
            const Terms inSceneOrder = sumInOrder(p, single, sceneOrder);
            ++count;
            if (!sameBits(inSceneOrder.diffuse, expected.diffuse) || !sameBits(inSceneOrder.specular, expected.specular)) {
                ++differ;
            }
            ASSERT_TRUE(sameBits(scalar.diffuse, expected.diffuse) && sameBits(scalar.specular, expected.specular))
                << "scalar shade at point " << count;
            ASSERT_TRUE(sameBits(shades.diffuse.at(i), expected.diffuse) &&
                        sameBits(shades.specular.at(i), expected.specular))
                << "packet shade at point " << count;
        }
    }
    *sceneOrderShare = static_cast<double>(differ) / count;
}

TEST(LightOrder, TheTracersSumIsTheDefinedOrdersBitForBit) {
    for (const char* text : {kPointPointDirectional, kMixedScene}) {
        double share = 0.0;
        expectTheDefinedOrdersSum(text, &share);
        if (HasFatalFailure()) return;
        std::printf("[ measured ] %zu lights: the sum in scene order differs in its bits at %.1f%% of 100,000 points\n",
                    parse(text).lights.size(), 100.0 * share);
        EXPECT_GT(share, 0.05) << "the orders must differ somewhere for this test to mean anything";
    }
}

}  // namespace
