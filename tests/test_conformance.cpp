// The course's own scenes (../shared/conformance/cse167, when present) parse and
// `shadecheck info` reports what each contains. Skipped when the folder is absent.
#include <filesystem>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "support/run_command.h"

namespace {

using nlohmann::json;

const std::filesystem::path folder = std::filesystem::path(SHADECHECK_SOURCE_DIR) / ".." / "shared" / "conformance" / "cse167";

json info(const std::string& name) {
    std::filesystem::path scene = folder / name;
    auto result = shadecheck::test_support::runCommand(std::string(SHADECHECK_BINARY) + " info --json '" + scene.string() + "'");
    EXPECT_EQ(result.exitCode, 0) << scene << ": " << result.err;
    EXPECT_TRUE(result.err.empty()) << result.err;
    return result.exitCode == 0 ? json::parse(result.out) : json::object();
}

int countKind(const json& objects, const std::string& kind) {
    int count = 0;
    for (const json& object : objects) count += object["kind"] == kind ? 1 : 0;
    return count;
}

class Conformance : public ::testing::Test {
protected:
    void SetUp() override {
        if (!std::filesystem::is_directory(folder)) GTEST_SKIP() << folder << " not found: course scenes not checked";
    }
};

TEST_F(Conformance, EverySceneFileParses) {
    int scenes = 0;
    for (const auto& entry : std::filesystem::directory_iterator(folder)) {
        std::string extension = entry.path().extension().string();
        if (extension != ".test" && extension != ".txt") continue;
        json scene = info(entry.path().filename().string());
        EXPECT_FALSE(scene.empty()) << entry.path();
        ++scenes;
    }
    EXPECT_GE(scenes, 4);
}

TEST_F(Conformance, Scene1IsAQuadUnderTwoLights) {
    json scene = info("scene1.test");
    EXPECT_EQ(scene["dialect"], "hw3");
    EXPECT_EQ(scene["size"], json::array({640, 480}));
    EXPECT_EQ(scene["camera"]["fovy_degrees"], 30.0);
    EXPECT_EQ(scene["camera"]["eye"], json::array({-4.0, -4.0, 4.0}));
    ASSERT_EQ(scene["lights"].size(), 2u);
    EXPECT_EQ(scene["lights"][0]["type"], "directional");
    EXPECT_EQ(scene["lights"][1]["type"], "point");
    ASSERT_EQ(scene["objects"].size(), 1u);  // two `tri`s, one transform, one material
    EXPECT_EQ(scene["triangles"], 2);
    EXPECT_EQ(scene["objects"][0]["material"]["diffuse"], json::array({1.0, 0.0, 0.0}));
    EXPECT_EQ(scene["effects"]["shadows"], true);
    EXPECT_EQ(scene["effects"]["reflection"], false);  // specular 0 0 0
}

TEST_F(Conformance, Scene4IsATableOfCubesAndEllipsoids) {
    for (const char* name : {"scene4-ambient.test", "scene4-specular.test"}) {
        json scene = info(name);
        EXPECT_EQ(scene["dialect"], "hw3") << name;
        EXPECT_EQ(countKind(scene["objects"], "triangles"), 5) << name;  // table top and four legs
        EXPECT_EQ(countKind(scene["objects"], "sphere"), 6) << name;
        ASSERT_EQ(scene["lights"].size(), 1u) << name;
        EXPECT_EQ(scene["lights"][0]["type"], "point") << name;
        EXPECT_EQ(scene["effects"]["shadows"], true) << name;
    }
    // Reflection is called for only where some material is specular.
    EXPECT_EQ(info("scene4-ambient.test")["effects"]["reflection"], false);
    EXPECT_EQ(info("scene4-specular.test")["effects"]["reflection"], true);
    EXPECT_EQ(info("scene4-ambient.test")["objects"][0]["material"]["ambient"], json::array({0.7, 0.7, 1.0}));
}

TEST_F(Conformance, Hw2DemoIsATeapotAmongPillars) {
    json scene = info("hw2-demo.txt");
    EXPECT_EQ(scene["dialect"], "hw2");
    EXPECT_EQ(scene["size"], json::array({500, 500}));
    ASSERT_EQ(scene["lights"].size(), 2u);
    EXPECT_EQ(scene["lights"][0]["type"], "directional");  // w = 0
    EXPECT_EQ(scene["lights"][1]["type"], "point");
    EXPECT_EQ(countKind(scene["objects"], "teapot"), 1);
    EXPECT_EQ(countKind(scene["objects"], "cube"), 5);    // floor and four pillars
    EXPECT_EQ(countKind(scene["objects"], "sphere"), 4);
    EXPECT_EQ(scene["effects"]["shadows"], false);
    EXPECT_EQ(scene["effects"]["reflection"], false);
}

}  // namespace
