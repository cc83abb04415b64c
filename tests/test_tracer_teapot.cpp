// The tracer's `exact` mode on teapots: the Bezier surface, not the tessellation. It does
// not depend on the scene's level, Phong on the mesh converges to it as the level grows,
// secondary rays leave the refined point without acne, and it is deterministic.
#include <cmath>
#include <cstring>
#include <filesystem>
#include <string>

#include <glm/glm.hpp>
#include <gtest/gtest.h>

#include "image/aov.h"
#include "raytrace/camera_rays.h"
#include "raytrace/teapot_surface.h"
#include "raytrace/tracer.h"
#include "scenes/camera.h"
#include "scenes/parser.h"
#include "support/bezier_crossings.h"

namespace {

using namespace shadecheck;
using raytrace::TraceShading;

const std::filesystem::path lecture =
    std::filesystem::path(SHADECHECK_SOURCE_DIR) / "scenes" / "catalog" / "lecture" / "mytest3.scene";

// A teapot lit by a point light at the eye, shadows on: every point the eye sees is lit,
// so any shadowed pixel would be acne.
constexpr const char* teapotUnderEyeLight = R"(
size 160 120
camera 0 1.5 4  0 0 0  0 1 0  35
shadows on
light 0 1.5 4 1   1 1 1 1
ambient 0.1 0.1 0.1 1
diffuse 0.5 0.5 0.5 1
specular 0.5 0.5 0.5 1
shininess 50
teapot 1
)";

scenes::Scene parse(const std::string& text, int level = 12) {
    scenes::ParseOptions options;
    options.tessellationLevel = level;
    return scenes::parseSceneText(text, "test.scene", ".", options);
}

scenes::Scene lectureScene(int level) {
    scenes::ParseOptions options;
    options.tessellationLevel = level;
    return scenes::parseSceneFile(lecture, options);
}

image::Frame render(const scenes::Scene& scene, TraceShading shading, int threads = 0,
                    scenes::Effects allowed = scenes::Effects::all(), raytrace::TraceStats* stats = nullptr) {
    raytrace::TraceOptions options;
    options.shading = shading;
    options.threads = threads;
    options.allowedEffects = allowed;
    return raytrace::trace(scene, options, stats);
}

void expectIdentical(const image::Frame& a, const image::Frame& b) {
    ASSERT_EQ(a.channelNames(), b.channelNames());
    for (const std::string& name : a.channelNames()) {
        auto x = a.channel(name), y = b.channel(name);
        ASSERT_EQ(std::memcmp(x.data(), y.data(), x.size_bytes()), 0) << "channel " << name << " differs";
    }
}

glm::dvec3 color(const image::Frame& f, int x, int y) { return {f.at("R", x, y), f.at("G", x, y), f.at("B", x, y)}; }
glm::dvec3 normal(const image::Frame& f, int x, int y) {
    return {f.at(image::aov::normal[0], x, y), f.at(image::aov::normal[1], x, y), f.at(image::aov::normal[2], x, y)};
}

// RMS colour difference over the pixels where both frames see object `id`.
double rmsOn(const image::Frame& a, const image::Frame& b, int id) {
    double sum = 0.0;
    std::size_t count = 0;
    for (int y = 0; y < a.height(); ++y) {
        for (int x = 0; x < a.width(); ++x) {
            if (a.at(image::aov::objectId, x, y) != id || b.at(image::aov::objectId, x, y) != id) continue;
            const glm::dvec3 d = color(a, x, y) - color(b, x, y);
            sum += glm::dot(d, d) / 3.0;
            ++count;
        }
    }
    EXPECT_GT(count, 500u);
    return std::sqrt(sum / double(count));
}

TEST(TracerTeapot, ExactIsTheSameSurfaceAtEveryTessellationLevel) {
    // The scene's level only changes the mesh the other modes shade.
    expectIdentical(render(lectureScene(3), TraceShading::exact), render(lectureScene(40), TraceShading::exact));
}

TEST(TracerTeapot, ExactNormalsAreUnitAndDifferFromTheMeshs) {
    const scenes::Scene scene = lectureScene(12);
    raytrace::TraceStats stats;
    const image::Frame exact = render(scene, TraceShading::exact, 0, scenes::Effects::all(), &stats);
    const image::Frame phong = render(scene, TraceShading::phong);
    const int teapot = scene.objects[1].id;
    double largestAngle = 0.0;
    for (int y = 0; y < exact.height(); ++y) {
        for (int x = 0; x < exact.width(); ++x) {
            if (exact.at(image::aov::objectId, x, y) != teapot) continue;
            const glm::dvec3 n = normal(exact, x, y);
            ASSERT_NEAR(glm::length(n), 1.0, 1e-6) << x << "," << y;
            if (phong.at(image::aov::objectId, x, y) == teapot)
                largestAngle = std::max(largestAngle, std::acos(std::min(1.0, glm::dot(n, normal(phong, x, y)))));
        }
    }
    // Level 12's interpolated normals are off by up to ~1e-2 rad (pi/24 per edge); the
    // patches' are the surface's own.
    EXPECT_GT(largestAngle, 1e-3);
    EXPECT_GT(stats.refinedHits, 1000u);
    EXPECT_LE(stats.refinementFallbacks * 1000, stats.refinedHits) << stats.refinementFallbacks << " fallbacks";
    EXPECT_EQ(exact.metadata().at(std::string(raytrace::refinementKey)),
              "refined=" + std::to_string(stats.refinedHits) + " fallback=" + std::to_string(stats.refinementFallbacks));
}

TEST(TracerTeapot, PhongOnTheMeshConvergesToExactAsTheLevelGrows) {
    double previous = 1.0;
    for (int level : {4, 8, 16, 32}) {
        const scenes::Scene scene = lectureScene(level);
        const double rms = rmsOn(render(scene, TraceShading::exact), render(scene, TraceShading::phong), scene.objects[1].id);
        std::printf("level %d: RMS |exact - phong| on the teapot %.3g\n", level, rms);
        // A chord's normal error falls as 1/level, the colour error with it (roughly
        // halving; the highlight's pixels make it noisier than the normals).
        EXPECT_LT(rms, 0.8 * previous) << "level " << level;
        previous = rms;
    }
}

// Secondary rays leave 1e-4 of the scene's extent off the refined point; the inflated
// mesh around it sticks out further, but its hits behind the ray's origin are filtered
// out (teapot_geometry.h). Where the eye looks just past the lid onto the rim's inner
// lip, the shadow ray, that far beside the primary ray, may still clip the lid's edge:
// a grazing occluder. Acne from the surface around the point would darken hundreds.
TEST(TracerTeapot, NoShadowAcneFromTheRefinedPoints) {
    const scenes::Scene scene = parse(teapotUnderEyeLight);
    ASSERT_TRUE(scene.effects.shadows);
    const image::Frame lit = render(scene, TraceShading::exact);
    const image::Frame unshadowed = render(scene, TraceShading::exact, 0, scenes::Effects{});
    std::size_t facing = 0, darkened = 0;
    for (int y = 0; y < lit.height(); ++y) {
        for (int x = 0; x < lit.width(); ++x) {
            if (lit.at(image::aov::coverage, x, y) == 0.0f) continue;
            const glm::dvec3 p(lit.at(image::aov::position[0], x, y), lit.at(image::aov::position[1], x, y),
                               lit.at(image::aov::position[2], x, y));
            if (glm::dot(normal(lit, x, y), -glm::normalize(p)) <= 0.02) continue;  // N.L, the light at the eye
            ++facing;
            if (lit.at("diffuse.R", x, y) != unshadowed.at("diffuse.R", x, y)) ++darkened;
        }
    }
    EXPECT_GT(facing, 3000u);
    EXPECT_LE(darkened * 1000, facing) << darkened << " of " << facing << " pixels facing the light are shadowed";
    std::printf("%zu of %zu pixels facing the light at the eye are shadowed\n", darkened, facing);
}

// Every pixel of an exact frame against a brute-force solve of its camera ray (Bezier
// subdivision, no mesh, no Newton): the same pixels covered, silhouettes included, and
// the same depth to 1e-6 of the teapot's size (plus the float rounding of the Z layer).
TEST(TracerTeapot, EveryPixelIsTheBruteForceSurfaceHit) {
    const scenes::Scene scene = parse(R"(
size 96 72
camera 0.3 1.2 3.2  0 0.1 0  0 1 0  40
light 0 1 1 0   1 1 1 1
diffuse 0.5 0.5 0.5 1
rotate 0 1 0 30
teapot 1.1
)");
    const image::Frame frame = render(scene, TraceShading::exact);
    const scenes::Object& teapot = scene.objects[0];
    const raytrace::TeapotSurface surface = raytrace::makeTeapotSurface(
        glm::dmat4(scene.camera.view) * glm::dmat4(teapot.model), *teapot.teapotSize);
    std::vector<scenes::ControlNet> nets;
    for (int p = 0; p < scenes::teapotPatchCount; ++p) {
        scenes::ControlNet net = scenes::teapotControlNet(p);
        for (glm::dvec3& q : net) q = glm::dvec3(surface.newellToEye * glm::dvec4(q, 1.0));
        nets.push_back(net);
    }
    const raytrace::CameraRays camera(scene.camera, scene.width, scene.height);
    const double size = 3.2 * *teapot.teapotSize;  // its length, spout to handle
    std::size_t covered = 0;
    for (int y = 0; y < scene.height; ++y) {
        for (int x = 0; x < scene.width; ++x) {
            const glm::dvec3 d(camera.direction(x, y));  // z = -1: t is the depth
            const auto crossings = test_support::bezierCrossings(nets, glm::dvec3(0.0), d, camera.tnear(), 1e-10 * size);
            const bool hit = !crossings.empty() && crossings.front() <= camera.tfar();
            EXPECT_EQ(frame.at(image::aov::coverage, x, y) != 0.0f, hit) << x << "," << y;
            if (hit != (frame.at(image::aov::coverage, x, y) != 0.0f)) continue;
            if (!hit) continue;
            ++covered;
            const double depth = frame.at(image::aov::depth, x, y);
            EXPECT_NEAR(depth, crossings.front(), 1e-6 * size + 1.2e-7 * depth) << x << "," << y;
        }
    }
    EXPECT_GT(covered, 1500u);
}

TEST(TracerTeapot, BitIdenticalAcrossRunsAndThreadCounts) {
    const scenes::Scene scene = parse(teapotUnderEyeLight);
    raytrace::TraceStats one, two;
    const image::Frame a = render(scene, TraceShading::exact, 1, scenes::Effects::all(), &one);
    const image::Frame b = render(scene, TraceShading::exact, 2, scenes::Effects::all(), &two);
    expectIdentical(a, b);
    expectIdentical(b, render(scene, TraceShading::exact, 2));
    EXPECT_EQ(one.refinedHits, two.refinedHits);
    EXPECT_EQ(one.refinementFallbacks, two.refinementFallbacks);
}

}  // namespace
