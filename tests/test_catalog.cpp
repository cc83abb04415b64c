// The shipped catalog: every scene parses, says what it shows, and the artifact scenes
// set up the artifact they are named for (checked with the shared formulas on the
// scene's own mesh vertices and on the exact sphere, before any renderer runs).
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include <glm/gtc/matrix_inverse.hpp>
#include <gtest/gtest.h>

#include "scenes/parser.h"
#include "shading/shading.h"

namespace {

using namespace shadecheck;
using scenes::Scene;

const std::filesystem::path catalog = std::filesystem::path(SHADECHECK_SOURCE_DIR) / "scenes" / "catalog";

Scene load(const std::string& name) { return scenes::parseSceneFile(catalog / name); }

TEST(Catalog, EverySceneParsesAndStartsWithAComment) {
    int count = 0;
    for (const auto& entry : std::filesystem::recursive_directory_iterator(catalog)) {
        if (entry.path().extension() != ".scene") continue;
        ++count;
        std::ifstream in(entry.path());
        std::string first;
        std::getline(in, first);
        EXPECT_TRUE(first.starts_with("# ") && first.size() > 10) << entry.path() << " starts with '" << first << "'";
        EXPECT_NO_THROW(scenes::parseSceneFile(entry.path())) << entry.path();
    }
    EXPECT_GE(count, 5);
}

TEST(Catalog, LectureSceneIsTheMytest3Setup) {
    Scene scene = load("lecture/mytest3.scene");
    EXPECT_EQ(scene.dialect, scenes::Dialect::hw2);
    ASSERT_EQ(scene.lights.size(), 2u);
    // Both lights are given in world space and moved to eye space by the view matrix.
    const glm::mat4& view = scene.camera.view;
    glm::vec3 towardsLight0 = glm::normalize(glm::mat3(view) * glm::vec3(0.5f, 0.0f, 0.0f));
    EXPECT_EQ(scene.lights[0].type, scenes::LightType::directional);
    EXPECT_LT(glm::length(scene.lights[0].direction - towardsLight0), 1e-6f);
    EXPECT_EQ(scene.lights[0].color, glm::vec3(1.0f, 0.5f, 0.0f));
    EXPECT_EQ(scene.lights[1].type, scenes::LightType::point);
    EXPECT_LT(glm::length(scene.lights[1].position - glm::vec3(view * glm::vec4(0.0f, -0.5f, 0.0f, 1.0f))), 1e-6f);
    EXPECT_EQ(scene.lights[1].color, glm::vec3(0.0f, 0.5f, 1.0f));
    const scenes::Object& teapot = scene.objects.at(1);
    EXPECT_EQ(teapot.kind, scenes::ShapeKind::teapot);
    EXPECT_EQ(teapot.material.ambient, glm::vec3(0.2f));
    EXPECT_EQ(teapot.material.diffuse, glm::vec3(0.5f));
    EXPECT_EQ(teapot.material.specular, glm::vec3(1.0f));
    EXPECT_EQ(teapot.material.shininess, 100.0f);
}

// The specular term of a scene's first (directional) light on one object, evaluated
// in eye space with the shared formula, at object-space points and normals.
struct SpecularProbe {
    SpecularProbe(const Scene& scene, const scenes::Object& object)
        : modelView(scene.camera.view * object.model),
          normalMatrix(glm::inverseTranspose(glm::mat3(modelView))),
          light(shading::directionalLight(scene.lights.at(0).direction, scene.lights.at(0).color)),
          material(object.material) {}

    float operator()(glm::vec3 position, glm::vec3 normal) const {
        glm::vec3 p = glm::vec3(modelView * glm::vec4(position, 1.0f));
        glm::vec3 n = glm::normalize(normalMatrix * normal);
        glm::vec3 toEye = glm::normalize(-p);
        if (glm::dot(n, toEye) <= 0.0f) return 0.0f;  // facing away: not visible
        return shading::blinnPhong(light, n, toEye, material.diffuse, material.specular, material.shininess)
            .specular.x;
    }

    glm::mat4 modelView;
    glm::mat3 normalMatrix;
    shading::LightSample light;
    scenes::Material material;
};

// The highest specular value on the exact unit sphere, sampled every 0.25 degrees.
float exactPeak(const SpecularProbe& specularAt) {
    float peak = 0.0f;
    for (int i = 1; i < 720; ++i) {
        float polar = glm::radians(0.25f * static_cast<float>(i));
        for (int j = 0; j < 1440; ++j) {
            float azimuth = glm::radians(0.25f * static_cast<float>(j));
            glm::vec3 n(std::sin(polar) * std::cos(azimuth), std::sin(polar) * std::sin(azimuth), std::cos(polar));
            peak = std::max(peak, specularAt(n, n));
        }
    }
    return peak;
}

TEST(Catalog, MissedHighlightSceneHasItsPeakFarFromEveryVertex) {
    Scene scene = load("artifacts/missed-highlight.scene");
    const scenes::Mesh& mesh = scene.objects.at(0).mesh;
    SpecularProbe specularAt(scene, scene.objects.at(0));
    float peak = exactPeak(specularAt);
    float brightestVertex = 0.0f;
    for (std::size_t v = 0; v < mesh.positions.size(); ++v) {
        brightestVertex = std::max(brightestVertex, specularAt(mesh.positions[v], mesh.normals[v]));
    }
    EXPECT_GT(peak, 0.95f);  // the true surface shows a full highlight...
    EXPECT_LT(brightestVertex, 1e-3f * peak) << "peak " << peak;  // ...that no vertex sees
}

TEST(Catalog, HighlightSmearSceneHasItsPeakOnAVertexOfLargeTriangles) {
    Scene scene = load("artifacts/highlight-smear.scene");
    const scenes::Mesh& mesh = scene.objects.at(0).mesh;
    SpecularProbe specularAt(scene, scene.objects.at(0));
    std::size_t brightest = 0;
    float brightestValue = 0.0f;
    for (std::size_t v = 0; v < mesh.positions.size(); ++v) {
        float value = specularAt(mesh.positions[v], mesh.normals[v]);
        if (value > brightestValue) brightest = v, brightestValue = value;
    }
    EXPECT_GT(brightestValue, 0.99f * exactPeak(specularAt));
    // Gouraud's value at the centroid of a triangle around that vertex is about a
    // third of the peak; the exact surface there shows almost nothing.
    for (glm::uvec3 t : mesh.triangles) {
        if (t.x != brightest && t.y != brightest && t.z != brightest) continue;
        glm::vec3 centroid = (mesh.positions[t.x] + mesh.positions[t.y] + mesh.positions[t.z]) / 3.0f;
        float gouraud = 0.0f;
        for (unsigned v : {t.x, t.y, t.z}) gouraud += specularAt(mesh.positions[v], mesh.normals[v]) / 3.0f;
        float exact = specularAt(centroid, glm::normalize(centroid));
        EXPECT_GT(gouraud, 0.3f * brightestValue);
        EXPECT_LT(exact, 0.05f * gouraud);
    }
}

TEST(Catalog, AnalyticScenesCallForTheEffectsTheySayTheyShow) {
    Scene quad = load("analytic/quad-directional.scene");
    EXPECT_FALSE(quad.effects.shadows);
    EXPECT_FALSE(quad.effects.reflection);
    Scene sphere = load("analytic/sphere-point-attenuation.scene");
    EXPECT_TRUE(sphere.effects.attenuation);
    EXPECT_EQ(sphere.lights.at(0).attenuation, glm::vec3(1.0f, 0.5f, 0.25f));
    EXPECT_TRUE(sphere.objects.at(0).sphere.has_value());
    Scene spot = load("analytic/spot-on-quad.scene");
    EXPECT_TRUE(spot.effects.spotLights);
    EXPECT_TRUE(spot.effects.attenuation);
}

}  // namespace
