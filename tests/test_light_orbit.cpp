// Tests of the light orbit (verify/light_orbit.h): the arc's angles, what each
// kind of light keeps and what turns, and the renders along it.
#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

#include <glm/glm.hpp>
#include <gtest/gtest.h>

#include "scenes/parser.h"
#include "verify/light_orbit.h"

namespace shadecheck::verify {
namespace {

using scenes::Light;
using scenes::LightType;

constexpr float tolerance = 1e-6f;

void expectNear(const glm::vec3& expected, const glm::vec3& actual) {
    EXPECT_NEAR(expected.x, actual.x, tolerance) << "x";
    EXPECT_NEAR(expected.y, actual.y, tolerance) << "y";
    EXPECT_NEAR(expected.z, actual.z, tolerance) << "z";
}

Light directional(glm::vec3 towards) {
    Light light;
    light.type = LightType::directional;
    light.direction = glm::normalize(towards);
    light.color = glm::vec3(1.0f);
    return light;
}

TEST(LightOrbit, AzimuthsSpanTheArcInEqualSteps) {
    LightOrbit orbit{5, 80.0};
    EXPECT_DOUBLE_EQ(-80.0, orbitAzimuthDegrees(orbit, 0));
    EXPECT_DOUBLE_EQ(-40.0, orbitAzimuthDegrees(orbit, 1));
    EXPECT_DOUBLE_EQ(0.0, orbitAzimuthDegrees(orbit, 2));
    EXPECT_DOUBLE_EQ(80.0, orbitAzimuthDegrees(orbit, 4));
    EXPECT_DOUBLE_EQ(0.0, orbitAzimuthDegrees(LightOrbit{1, 80.0}, 0));
}

TEST(LightOrbit, RejectsBadOrbits) {
    EXPECT_THROW(validate(LightOrbit{0, 75.0}), std::invalid_argument);
    EXPECT_THROW(validate(LightOrbit{1001, 75.0}), std::invalid_argument);
    EXPECT_THROW(validate(LightOrbit{10, 0.0}), std::invalid_argument);
    EXPECT_THROW(validate(LightOrbit{10, std::nan("")}), std::invalid_argument);
    EXPECT_NO_THROW(validate(LightOrbit{10, 180.0}));
}

TEST(LightOrbit, DirectionalLightTurnsAboutTheVerticalKeepingItsElevation) {
    // From the right (+x), 30 degrees up: azimuth 0 puts it towards the eye (+z), 90 back
    // to the right, -90 to the left; y (the elevation) never changes.
    const float up = std::sin(glm::radians(30.0f)), across = std::cos(glm::radians(30.0f));
    const Light light = directional({across, up, 0.0f});
    const glm::vec3 center(0.0f, 0.0f, -5.0f);
    expectNear({0.0f, up, across}, orbitLight(light, center, 0.0).direction);
    expectNear({across, up, 0.0f}, orbitLight(light, center, 90.0).direction);
    expectNear({-across, up, 0.0f}, orbitLight(light, center, -90.0).direction);
    const float half = std::sqrt(0.5f);
    expectNear({across * half, up, across * half}, orbitLight(light, center, 45.0).direction);
    EXPECT_EQ(light.color, orbitLight(light, center, 45.0).color);
}

TEST(LightOrbit, PointLightKeepsHeightAndDistanceFromTheAxisThroughTheLookAtPoint) {
    Light light;
    light.type = LightType::point;
    light.position = {3.0f, 2.0f, -5.0f};  // 3 to the right of the look-at point, 2 above it
    light.attenuation = {1.0f, 0.5f, 0.0f};
    const glm::vec3 center(0.0f, 0.0f, -5.0f);
    const Light front = orbitLight(light, center, 0.0);
    expectNear({0.0f, 2.0f, -2.0f}, front.position);  // towards the eye by 3
    EXPECT_EQ(light.attenuation, front.attenuation);
    expectNear({-3.0f, 2.0f, -5.0f}, orbitLight(light, center, -90.0).position);
}

TEST(LightOrbit, SpotLightsBeamTurnsWithIt) {
    Light light;
    light.type = LightType::spot;
    light.position = {2.0f, 0.0f, -4.0f};
    light.direction = {-1.0f, 0.0f, 0.0f};  // aimed at the look-at point
    const Light turned = orbitLight(light, {0.0f, 0.0f, -4.0f}, 0.0);
    expectNear({0.0f, 0.0f, -2.0f}, turned.position);
    expectNear({0.0f, 0.0f, -1.0f}, turned.direction);  // still aimed at it
}

TEST(LightOrbit, ALightOffTheAxisTurnsToTheAzimuthALightOnItStaysPut) {
    // A light just off the vertical axis still turns: from azimuth 0 (towards the eye,
    // +z) to 60 degrees, keeping its elevation; one exactly on the axis has no azimuth.
    const Light nearAxis = directional(glm::normalize(glm::vec3{0.0f, 1.0f, 1e-3f}));
    const Light turned = orbitLight(nearAxis, {0.0f, 0.0f, -5.0f}, 60.0);
    EXPECT_NEAR(std::atan2(turned.direction.x, turned.direction.z), std::numbers::pi / 3.0, 1e-5);
    EXPECT_NEAR(turned.direction.y, nearAxis.direction.y, 1e-6);
    const Light above = directional({0.0f, 1.0f, 0.0f});
    EXPECT_EQ(orbitLight(above, {0.0f, 0.0f, -5.0f}, 60.0).direction, above.direction);
}

TEST(LightOrbit, RendersEveryFrameInEveryModeAndTheHighlightMoves) {
    const std::string path = std::string(SHADECHECK_SOURCE_DIR) + "/scenes/catalog/artifacts/missed-highlight.scene";
    scenes::ParseOptions parse;
    parse.width = 48;
    parse.height = 48;
    const scenes::Scene scene = scenes::parseSceneFile(path, parse);
    std::vector<OrbitFrame> seen;
    std::vector<std::size_t> progress;
    renderLightOrbit(
        scene, LightOrbit{3, 60.0}, {scenes::ShadingMode::gouraud, scenes::ShadingMode::phong}, true,
        [&](const OrbitFrame& frame) {
            OrbitFrame copy;
            copy.index = frame.index;
            copy.azimuthDegrees = frame.azimuthDegrees;
            copy.peakSpecular = frame.peakSpecular;
            copy.exactPeakSpecular = frame.exactPeakSpecular;
            for (const auto& [mode, picture] : frame.renders) {
                copy.renders.emplace_back(mode, picture);
            }
            seen.push_back(std::move(copy));
        },
        [&](std::size_t done, std::size_t total) {
            EXPECT_EQ(3u, total);
            progress.push_back(done);
        });
    ASSERT_EQ(3u, seen.size());
    EXPECT_EQ((std::vector<std::size_t>{1, 2, 3}), progress);
    for (int i = 0; i < 3; ++i) {
        const OrbitFrame& f = seen[static_cast<std::size_t>(i)];
        EXPECT_EQ(i, f.index);
        EXPECT_DOUBLE_EQ(-60.0 + 60.0 * i, f.azimuthDegrees);
        ASSERT_EQ(2u, f.renders.size());
        EXPECT_EQ(scenes::ShadingMode::gouraud, f.renders[0].first);
        EXPECT_EQ(scenes::ShadingMode::phong, f.renders[1].first);
        EXPECT_EQ(48, f.renders[0].second.width());
        ASSERT_TRUE(f.exactPeakSpecular.has_value());
        // A white light on a white specular sphere: the true peak is near 1 wherever the
        // light is (it stays in front), and Phong, per pixel, comes close to it.
        EXPECT_GT(*f.exactPeakSpecular, 0.8) << "frame " << i;
        EXPECT_GT(f.peakSpecular[1], 0.5) << "frame " << i;
    }
    // The light moved: the first and last frames differ.
    const auto& first = seen.front().renders[1].second.channel("specular.R");
    const auto& last = seen.back().renders[1].second.channel("specular.R");
    EXPECT_FALSE(std::equal(first.begin(), first.end(), last.begin()));
}

TEST(LightOrbit, CandidateLevelsAreTheScenesAndCoarserOnes) {
    scenes::Scene scene;
    scene.tessellationLevel = 12;
    scenes::Object sphere;
    sphere.kind = scenes::ShapeKind::sphere;
    scene.objects.push_back(sphere);
    EXPECT_EQ((std::vector<int>{12, 8, 6, 4, 3, 2}), orbitLevelCandidates(scene));
    EXPECT_EQ((std::vector<int>{}), finerOrbitLevels(scene));
    scene.tessellationLevel = 3;
    EXPECT_EQ((std::vector<int>{3, 2}), orbitLevelCandidates(scene));
    EXPECT_EQ((std::vector<int>{4, 6, 8, 12}), finerOrbitLevels(scene));
    scene.objects.clear();  // nothing tessellated: the level changes nothing
    EXPECT_EQ((std::vector<int>{3}), orbitLevelCandidates(scene));
    EXPECT_EQ((std::vector<int>{}), finerOrbitLevels(scene));
}

// The choice is the candidate whose Gouraud peaks spread most, measured on the orbit at
// that level: the same peaks a plain render of that orbit gives.
TEST(LightOrbit, ChoosesTheLevelWhereGouraudsPeakVariesMost) {
    const std::string path = std::string(SHADECHECK_SOURCE_DIR) + "/scenes/catalog/lecture/mytest3.scene";
    scenes::ParseOptions parse;
    parse.width = 64;
    parse.height = 48;
    const auto sceneAt = [&](int level) {
        scenes::ParseOptions at = parse;
        at.tessellationLevel = level;
        return scenes::parseSceneFile(path, at);
    };
    const LightOrbit probe{9, 75.0};
    const OrbitLevelChoice choice = chooseOrbitLevel({12, 4, 2}, sceneAt, probe);
    ASSERT_EQ(3u, choice.gouraudPeaks.size());
    double widest = 0.0;
    for (const auto& [level, range] : choice.gouraudPeaks) widest = std::max(widest, range.spread());
    const auto chosen = std::find_if(choice.gouraudPeaks.begin(), choice.gouraudPeaks.end(),
                                     [&](const auto& entry) { return entry.first == choice.level; });
    ASSERT_NE(choice.gouraudPeaks.end(), chosen);
    EXPECT_EQ(widest, chosen->second.spread());
    for (const auto& [level, range] : choice.gouraudPeaks) {
        std::vector<double> peaks;
        renderLightOrbit(sceneAt(level), probe, {scenes::ShadingMode::gouraud}, false,
                         [&](const OrbitFrame& frame) { peaks.push_back(frame.peakSpecular[0]); });
        EXPECT_EQ(rangeOf(peaks).low, range.low) << "level " << level;
        EXPECT_EQ(rangeOf(peaks).high, range.high) << "level " << level;
    }
    ASSERT_TRUE(choice.highlights.has_value());
    EXPECT_LE((*choice.highlights)[0], (*choice.highlights)[2]);
    EXPECT_LT((*choice.highlights)[2], 64);
    EXPECT_THROW(chooseOrbitLevel({}, sceneAt, probe), std::invalid_argument);
}

TEST(LightOrbit, SummarySaysWhatThePeaksShow) {
    const std::string pops = orbitSummary({0.02, 0.98}, {0.97, 1.0}, PeakRange{0.98, 1.0}, 0.05);
    EXPECT_NE(std::string::npos, pops.find("Gouraud's peak specular is 0.02-0.98, Phong's 0.97-1.00, the true surface's 0.98-1.00"))
        << pops;
    EXPECT_NE(std::string::npos, pops.find("flares up")) << pops;
    const std::string never = orbitSummary({0.0, 0.01}, {0.9, 0.95}, std::nullopt, 0.05);
    EXPECT_NE(std::string::npos, never.find("never shows")) << never;
    const std::string steady = orbitSummary({0.45, 0.52}, {0.53, 0.57}, std::nullopt, 0.05);
    EXPECT_NE(std::string::npos, steady.find("changes little")) << steady;
    EXPECT_EQ(std::string::npos, steady.find("flares")) << steady;
    EXPECT_DOUBLE_EQ(0.0, rangeOf({}).spread());
    EXPECT_DOUBLE_EQ(0.5, rangeOf({0.7, 0.2, 0.4}).spread());
}

TEST(LightOrbit, SceneWithoutLightsIsRefused) {
    scenes::Scene scene;
    scene.sourceName = "dark.scene";
    EXPECT_THROW(renderLightOrbit(scene, LightOrbit{}, {scenes::ShadingMode::phong}, false, [](const OrbitFrame&) {}),
                 std::invalid_argument);
}

}  // namespace
}  // namespace shadecheck::verify
