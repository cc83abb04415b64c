// Whole scenes through the parser: what a scene of each dialect turns into.
#include <filesystem>
#include <fstream>

#include <unistd.h>

#include <gtest/gtest.h>

#include "scenes/parser.h"
#include "scenes/tessellation.h"

namespace {

using namespace shadecheck::scenes;

Scene parse(const std::string& text, const ParseOptions& options = {}) {
    return parseSceneText(text, "test.scene", ".", options);
}

TEST(Parser, Hw3SceneBecomesObjectsLightsAndCamera) {
    Scene scene = parse(
        "size 200 100\n"
        "camera 0 0 5  0 0 0  0 1 0  40\n"
        "directional 0 0 1  .5 .5 .5\n"
        "point 1 1 1  1 1 1\n"
        "diffuse 1 0 0\n"
        "vertex -1 -1 0\nvertex 1 -1 0\nvertex 1 1 0\n"
        "tri 0 1 2\n"
        "sphere 0 0 -1 0.5\n");
    EXPECT_EQ(scene.dialect, Dialect::hw3);
    EXPECT_EQ(scene.dialectSource, DialectSource::detected);
    EXPECT_EQ(scene.width, 200);
    EXPECT_EQ(scene.height, 100);
    ASSERT_EQ(scene.lights.size(), 2u);
    ASSERT_EQ(scene.objects.size(), 2u);
    EXPECT_EQ(scene.objects[0].kind, ShapeKind::triangles);
    EXPECT_EQ(scene.objects[0].mesh.triangleCount(), 1u);
    EXPECT_EQ(scene.objects[0].mesh.normals[0], glm::vec3(0.0f, 0.0f, 1.0f));  // face normal, CCW
    EXPECT_EQ(scene.objects[1].kind, ShapeKind::sphere);
    ASSERT_TRUE(scene.objects[1].sphere.has_value());
    EXPECT_EQ(scene.objects[1].sphere->center, glm::vec3(0.0f, 0.0f, -1.0f));
    EXPECT_EQ(scene.objects[1].mesh.triangleCount(), sphereTriangleCount(defaultTessellationLevel));
    EXPECT_EQ(scene.objects[1].id, 1);
    EXPECT_EQ(scene.shading, ShadingMode::phong);
    EXPECT_EQ(scene.maxDepth, 5);
}

TEST(Parser, Hw2SceneUsesGlutShapes) {
    Scene scene = parse(
        "size 64 64\ncamera 0 -2 2 0 0 0 0 1 1 30\n"
        "light 0 0 1 0  1 1 1 1\n"
        "ambient .1 .1 .1 1\n"
        "teapot 0.5\ncube 1\nsphere 0.25\n");
    EXPECT_EQ(scene.dialect, Dialect::hw2);
    ASSERT_EQ(scene.objects.size(), 3u);
    EXPECT_EQ(scene.objects[0].kind, ShapeKind::teapot);
    EXPECT_EQ(scene.objects[0].mesh.triangleCount(), 64u * 12 * 12);
    EXPECT_EQ(scene.objects[1].mesh.triangleCount(), 12u);
    EXPECT_EQ(scene.objects[2].sphere->radius, 0.25f);
    EXPECT_EQ(scene.objects[2].material.ambient, glm::vec3(0.1f));
}

TEST(Parser, ShadecheckCommandsAreRead) {
    Scene scene = parse(
        "dialect hw3\nsize 8 8\ncamera 0 0 5 0 0 0 0 1 0 40\n"
        "shading flat\ntessellation 4\nshadows off\nmaxdepth 1\n"
        "spot 0 0 3  0 0 -1  30 2  1 1 1\n"
        "expect gouraud missed_highlight.count >= 1\n"
        "expect phong interior.max <= 1e-4\n"
        "output image.png\nmaxverts 3\nmaxvertnorms 0\n"
        "sphere 0 0 0 1\n");
    EXPECT_EQ(scene.dialectSource, DialectSource::sceneCommand);
    EXPECT_EQ(scene.shading, ShadingMode::flat);
    EXPECT_EQ(scene.tessellationLevel, 4);
    EXPECT_EQ(scene.objects[0].mesh.triangleCount(), sphereTriangleCount(4));
    EXPECT_FALSE(scene.effects.shadows);
    EXPECT_TRUE(scene.effects.spotLights);
    EXPECT_EQ(scene.outputName, "image.png");
    ASSERT_EQ(scene.expectations.size(), 2u);
    EXPECT_EQ(scene.expectations[0].mode, ShadingMode::gouraud);
    // Kept as written, each word where it stands: verify reads them with compare's
    // gate grammar (tests/test_verify.cpp).
    EXPECT_EQ(scene.expectations[0].metric.text, "missed_highlight.count");
    EXPECT_EQ(scene.expectations[0].metric.location.column, 16);
    EXPECT_EQ(scene.expectations[0].op.text, ">=");
    EXPECT_EQ(scene.expectations[0].bound.text, "1");
    EXPECT_EQ(scene.expectations[0].location.line, 9);
    EXPECT_EQ(scene.expectations[0].gateText(), "missed_highlight.count >= 1");
    EXPECT_EQ(scene.expectations[1].bound.text, "1e-4");
    EXPECT_EQ(scene.expectations[1].bound.location.column, 30);
    const Light& spot = scene.lights.at(0);
    EXPECT_EQ(spot.type, LightType::spot);
    EXPECT_EQ(spot.spotCutoffDegrees, 30.0f);
    EXPECT_EQ(spot.spotExponent, 2.0f);
    EXPECT_LT(glm::length(spot.direction - glm::vec3(0.0f, 0.0f, -1.0f)), 1e-6f);  // the view is a translation
}

TEST(Parser, ObjPathsAreRelativeToTheSceneFile) {
    auto dir = std::filesystem::temp_directory_path() / ("shadecheck-parser-" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir / "meshes");
    std::ofstream(dir / "meshes" / "tri.obj") << "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n";
    std::ofstream(dir / "scene.test") << "size 8 8\ncamera 0 0 5 0 0 0 0 1 0 40\nobj meshes/tri.obj\n";
    Scene scene = parseSceneFile(dir / "scene.test");
    std::filesystem::remove_all(dir);
    ASSERT_EQ(scene.objects.size(), 1u);
    EXPECT_EQ(scene.objects[0].kind, ShapeKind::obj);
    EXPECT_EQ(scene.objects[0].mesh.triangleCount(), 1u);
}

TEST(Parser, DepthRangeEnclosesTheSceneWithAMargin) {
    Scene scene = parse("size 8 8\ncamera 0 0 10 0 0 0 0 1 0 40\nsphere 0 0 0 2\n");
    // The exact sphere spans eye depths 8..12; its bounding box the same along z.
    EXPECT_LT(scene.camera.zNear, 8.0f);
    EXPECT_GT(scene.camera.zNear, 7.0f);
    EXPECT_GT(scene.camera.zFar, 12.0f);
    EXPECT_LT(scene.camera.zFar, 13.0f);
    ParseOptions fixed;
    fixed.zNear = 0.5f;
    fixed.zFar = 50.0f;
    Scene given = parse("size 8 8\ncamera 0 0 10 0 0 0 0 1 0 40\nsphere 0 0 0 2\n", fixed);
    EXPECT_EQ(given.camera.zNear, 0.5f);
    EXPECT_EQ(given.camera.zFar, 50.0f);
}

TEST(Parser, SizeOptionChangesTheAspect) {
    ParseOptions options;
    options.width = 400;
    options.height = 100;
    Scene scene = parse("size 100 100\ncamera 0 0 10 0 0 0 0 1 0 40\nsphere 0 0 0 2\n", options);
    EXPECT_EQ(scene.width, 400);
    // perspective(): [0][0] = 1 / (aspect tan(fovy/2)), [1][1] = 1 / tan(fovy/2)
    EXPECT_FLOAT_EQ(scene.camera.projection[1][1] / scene.camera.projection[0][0], 4.0f);
}

}  // namespace
