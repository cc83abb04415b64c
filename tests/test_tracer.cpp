// Tests of raytrace/: closed-form radiance, the shading modes against each other, the
// effects (only when called for), the ray counters, the camera and clipping, and
// determinism across runs and thread counts. Expected values are computed here in
// double from the formula (SCENE_LANGUAGE.md, "The shading model"), not with
// shading/, so a wrong use of the shared formula shows.
#include <algorithm>
#include <array>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <map>
#include <string>
#include <thread>
#include <vector>

#include <glm/glm.hpp>
#include <gtest/gtest.h>
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include "image/aov.h"
#include "image/png_io.h"
#include "raytrace/camera_rays.h"
#include "raytrace/tracer.h"
#include "scenes/parser.h"

namespace {

using namespace shadecheck;
using raytrace::TraceShading;
using glm::dvec3;

const std::filesystem::path catalog = std::filesystem::path(SHADECHECK_SOURCE_DIR) / "scenes" / "catalog";

scenes::Scene parse(const std::string& text, const scenes::ParseOptions& options = {}) {
    return scenes::parseSceneText(text, "test.scene", ".", options);
}

image::Frame render(const scenes::Scene& scene, TraceShading shading, raytrace::TraceStats* stats = nullptr,
                    int threads = 0, scenes::Effects allowed = {true, true, true, true}) {
    raytrace::TraceOptions options;
    options.shading = shading;
    options.threads = threads;
    options.allowedEffects = allowed;
    return raytrace::trace(scene, options, stats);
}

dvec3 rgb(const image::Frame& f, const std::array<std::string_view, 3>& layer, int x, int y) {
    return {f.at(layer[0], x, y), f.at(layer[1], x, y), f.at(layer[2], x, y)};
}

dvec3 unit(dvec3 v) { return v / std::sqrt(glm::dot(v, v)); }

// The formula, in double, for one light: kd max(N.L,0) + ks max(N.H,0)^s, H = unit(L+E).
struct Terms {
    dvec3 diffuse{0.0};
    dvec3 specular{0.0};
};
Terms blinnPhong(dvec3 n, dvec3 l, dvec3 e, dvec3 intensity, dvec3 kd, dvec3 ks, double shininess) {
    dvec3 h = unit(l + e);
    return {intensity * kd * std::max(glm::dot(n, l), 0.0),
            intensity * ks * std::pow(std::max(glm::dot(n, h), 0.0), shininess)};
}

void expectNear(dvec3 actual, dvec3 expected, double tolerance, const std::string& what) {
    for (int c = 0; c < 3; ++c) {
        EXPECT_NEAR(actual[c], expected[c], tolerance) << what << " channel " << c;
    }
}

// The pixel whose centre is nearest the image of a world point.
glm::ivec2 pixelOf(const scenes::Scene& scene, glm::vec3 world) {
    glm::dvec4 clip = glm::dmat4(scene.camera.projection) * glm::dmat4(scene.camera.view) * glm::dvec4(dvec3(world), 1.0);
    double nx = clip.x / clip.w, ny = clip.y / clip.w;
    return {static_cast<int>(std::floor((nx + 1.0) / 2.0 * scene.width)),
            static_cast<int>(std::floor((1.0 - ny) / 2.0 * scene.height))};
}

std::size_t coveredPixels(const image::Frame& f) {
    std::size_t n = 0;
    for (float a : f.channel(image::aov::coverage)) n += a > 0.0f;
    return n;
}

float maxOf(const image::Frame& f, std::string_view channel) {
    float m = 0.0f;
    for (float v : f.channel(channel)) m = std::max(m, v);
    return m;
}

// ---------------------------------------------------------------------------------
// Closed-form radiance.

// A unit sphere 5 units in front of the eye under one directional light. The centre
// pixel of an odd-sized image looks straight down the axis, so it sees the point
// nearest the eye: P = (0, 0, -4), N = E = (0, 0, 1) in eye space.
const char* sphereUnderDirectionalLight = R"(
size 101 101
camera 0 0 5  0 0 0  0 1 0  30
maxdepth 1
shadows off
tessellation 24
directional 0 0.6 0.8  0.9 0.8 0.7
ambient 0.05 0.1 0.15
emission 0.01 0.02 0.03
diffuse 0.6 0.5 0.4
specular 0.3 0.3 0.3
shininess 16
sphere 0 0 0 1
)";

TEST(TracerClosedForm, SphereCentrePixelUnderDirectionalLight) {
    scenes::Scene scene = parse(sphereUnderDirectionalLight);
    const dvec3 n(0, 0, 1), e(0, 0, 1), l = unit(dvec3(0, 0.6, 0.8));
    Terms t = blinnPhong(n, l, e, dvec3(0.9, 0.8, 0.7), dvec3(0.6, 0.5, 0.4), dvec3(0.3), 16.0);
    const dvec3 ambient = dvec3(0.05, 0.1, 0.15) + dvec3(0.01, 0.02, 0.03);
    // phong hits the tessellation's pole vertex, which lies on the sphere with the
    // analytic normal; exact hits the analytic sphere: both see the same point.
    for (TraceShading mode : {TraceShading::exact, TraceShading::phong}) {
        SCOPED_TRACE(std::string(raytrace::toString(mode)));
        image::Frame f = render(scene, mode);
        const int c = 50;
        EXPECT_EQ(f.at(image::aov::coverage, c, c), 1.0f);
        expectNear(rgb(f, image::aov::ambient, c, c), ambient, 1e-7, "ambient");
        expectNear(rgb(f, image::aov::diffuse, c, c), t.diffuse, 1e-6, "diffuse");
        expectNear(rgb(f, image::aov::specular, c, c), t.specular, 1e-5, "specular");
        expectNear(rgb(f, image::aov::color, c, c), ambient + t.diffuse + t.specular, 1e-5, "color");
        expectNear(rgb(f, image::aov::normal, c, c), n, 1e-6, "N");
        expectNear(rgb(f, image::aov::position, c, c), dvec3(0, 0, -4), 1e-5, "P");
        EXPECT_NEAR(f.at(image::aov::depth, c, c), 4.0, 1e-5);
        EXPECT_EQ(f.at(image::aov::objectId, c, c), 0.0f);
        // The background: A = 0, ids -1, color 0.
        EXPECT_EQ(f.at(image::aov::coverage, 0, 0), 0.0f);
        EXPECT_EQ(f.at(image::aov::objectId, 0, 0), image::aov::noId);
        EXPECT_EQ(f.at(image::aov::primitiveId, 0, 0), image::aov::noId);
        EXPECT_EQ(f.at("R", 0, 0), 0.0f);
    }
}

// A large square 3 units below the eye (seen head on) under a point light 2 units
// above it, attenuated by 1 / (1 + 0.5 d + 0.25 d^2). Every covered pixel is checked
// against the closed form at its own hit point, P taken from the P layer after
// checking that P is where the pixel's ray meets the plane, computed here from fovy
// (tan(fovy/2)) rather than from the projection matrix.
TEST(TracerClosedForm, PlaneUnderAttenuatedPointLight) {
    scenes::Scene scene = parse(R"(
size 64 48
camera 0 0 3  0 0 0  0 1 0  60
maxdepth 1
shadows off
attenuation 1 0.5 0.25
point 0.3 -0.2 1  1.0 0.9 0.8
ambient 0.02 0.02 0.02
diffuse 0.7 0.6 0.5
specular 0.25 0.25 0.25
shininess 10
vertex -10 -10 0
vertex +10 -10 0
vertex +10 +10 0
vertex -10 +10 0
tri 0 1 2
tri 0 2 3
)");
    ASSERT_TRUE(scene.effects.attenuation);
    image::Frame f = render(scene, TraceShading::phong);
    const dvec3 light(0.3, -0.2, -2.0);  // eye space: the camera only translates by -3 in z
    const double tanHalf = std::tan(30.0 * 3.14159265358979323846 / 180.0);
    const double aspect = 64.0 / 48.0;
    double brightest = 0.0;
    for (int y = 0; y < 48; ++y) {
        for (int x = 0; x < 64; ++x) {
            ASSERT_EQ(f.at(image::aov::coverage, x, y), 1.0f) << x << "," << y;
            double nx = (x + 0.5) / 64 * 2 - 1, ny = 1 - (y + 0.5) / 48 * 2;
            dvec3 p(nx * tanHalf * aspect * 3.0, ny * tanHalf * 3.0, -3.0);
            expectNear(rgb(f, image::aov::position, x, y), p, 2e-5, "P at " + std::to_string(x) + "," + std::to_string(y));
            dvec3 toLight = light - p;
            double d = std::sqrt(glm::dot(toLight, toLight));
            double atten = 1.0 / (1.0 + 0.5 * d + 0.25 * d * d);
            Terms t = blinnPhong(dvec3(0, 0, 1), toLight / d, unit(-p), dvec3(1.0, 0.9, 0.8) * atten,
                                 dvec3(0.7, 0.6, 0.5), dvec3(0.25), 10.0);
            dvec3 expected = dvec3(0.02) + t.diffuse + t.specular;
            expectNear(rgb(f, image::aov::color, x, y), expected, 1e-5, "color at " + std::to_string(x) + "," + std::to_string(y));
            brightest = std::max(brightest, expected.r);
        }
    }
    EXPECT_GT(brightest, 0.3);  // the test is not passing on a dark image
}

// Exact mode intersects the true ellipsoid of a scaled sphere: every hit lies on it
// and carries its normal, the inverse transpose of the scale applied to the sphere's.
TEST(TracerClosedForm, ExactEllipsoidSurfaceAndNormal) {
    scenes::Scene scene = parse(R"(
size 80 60
camera 0 0 10  0 0 0  0 1 0  30
maxdepth 1
shadows off
directional 0 0 1  1 1 1
diffuse 0.5 0.5 0.5
translate 0.5 0 0
scale 2 0.5 1
sphere 0 0 0 1
)");
    image::Frame f = render(scene, TraceShading::exact);
    std::size_t checked = 0;
    for (int y = 0; y < 60; ++y) {
        for (int x = 0; x < 80; ++x) {
            if (f.at(image::aov::coverage, x, y) == 0.0f) continue;
            dvec3 p = rgb(f, image::aov::position, x, y);
            dvec3 q = p - dvec3(0.5, 0.0, -10.0);  // object-space centre, in eye space
            double level = q.x * q.x / 4.0 + q.y * q.y / 0.25 + q.z * q.z;
            EXPECT_NEAR(level, 1.0, 1e-4) << x << "," << y;
            expectNear(rgb(f, image::aov::normal, x, y), unit(dvec3(q.x / 4.0, q.y / 0.25, q.z)), 1e-4, "N");
            ++checked;
        }
    }
    EXPECT_GT(checked, 200u);
}

// ---------------------------------------------------------------------------------
// The shading modes.

// missed-highlight.scene puts the highlight's peak in the middle of a quad, about 20
// degrees from every vertex: Phong shows it, Gouraud interpolates vertex values that
// all lie outside the lobe.
TEST(TracerModes, GouraudMissesTheHighlightPhongShows) {
    scenes::Scene scene = scenes::parseSceneFile(catalog / "artifacts" / "missed-highlight.scene");
    image::Frame phong = render(scene, TraceShading::phong);
    image::Frame gouraud = render(scene, TraceShading::gouraud);
    int px = 0, py = 0;
    float peak = 0.0f;
    for (int y = 0; y < phong.height(); ++y) {
        for (int x = 0; x < phong.width(); ++x) {
            float s = phong.at("specular.R", x, y);
            if (s > peak) {
                peak = s;
                px = x;
                py = y;
            }
        }
    }
    EXPECT_GT(peak, 0.9f) << "Phong shows the highlight";
    EXPECT_LT(gouraud.at("specular.R", px, py), 1e-3f) << "Gouraud misses it at (" << px << "," << py << ")";
    EXPECT_LT(maxOf(gouraud, "specular.R"), 0.01f);
    // Same geometry, same coverage and ids: only the shading differs.
    EXPECT_EQ(coveredPixels(phong), coveredPixels(gouraud));
    EXPECT_GT(coveredPixels(phong), 10000u);
    EXPECT_EQ(phong.at(image::aov::primitiveId, px, py), gouraud.at(image::aov::primitiveId, px, py));
}

// quad-directional.scene: N.L is the same everywhere on the square, so ambient +
// diffuse is 0.1 + 0.5 * 0.5 on every covered pixel in every mode.
TEST(TracerModes, ModesAgreeWhereTheNormalIsConstant) {
    scenes::Scene scene = scenes::parseSceneFile(catalog / "analytic" / "quad-directional.scene");
    image::Frame phong = render(scene, TraceShading::phong);
    std::size_t covered = coveredPixels(phong);
    EXPECT_GT(covered, 10000u);
    for (TraceShading mode : {TraceShading::gouraud, TraceShading::flat, TraceShading::exact}) {
        SCOPED_TRACE(std::string(raytrace::toString(mode)));
        image::Frame other = render(scene, mode);
        EXPECT_EQ(coveredPixels(other), covered);
        for (std::size_t p = 0; p < phong.pixelCount(); ++p) {
            if (phong.channel(image::aov::coverage)[p] == 0.0f) continue;
            for (int c = 0; c < 3; ++c) {
                ASSERT_NEAR(other.channel(image::aov::diffuse[c])[p], 0.25f, 2e-7f) << p;
                ASSERT_NEAR(phong.channel(image::aov::diffuse[c])[p], 0.25f, 2e-7f) << p;
                ASSERT_EQ(other.channel(image::aov::ambient[c])[p], 0.1f) << p;
            }
        }
    }
}

// Gouraud and flat evaluate the formula at the vertices: on quad-directional.scene
// (vertices (+-1, +-1, 0), eye 3 units away) each pixel's specular must be the
// vertex values computed here in double, interpolated with the barycentrics of the
// pixel's hit point (gouraud), or the provoking (last) vertex's value (flat).
TEST(TracerModes, GouraudAndFlatAreTheFormulaAtTheVertices) {
    scenes::Scene scene = scenes::parseSceneFile(catalog / "analytic" / "quad-directional.scene");
    image::Frame gouraud = render(scene, TraceShading::gouraud);
    image::Frame flat = render(scene, TraceShading::flat);
    const dvec3 corners[4] = {{-1, -1, -3}, {1, -1, -3}, {1, 1, -3}, {-1, 1, -3}};  // eye space
    const glm::ivec3 triangles[2] = {{0, 1, 2}, {0, 2, 3}};
    const dvec3 l = unit(dvec3(0, 0.866025, 0.5));
    auto vertexSpecular = [&](int k) {
        return blinnPhong(dvec3(0, 0, 1), l, unit(-corners[k]), dvec3(1), dvec3(0.5), dvec3(0.4), 20.0).specular.r;
    };
    std::size_t checked = 0;
    double spread = 0.0;
    for (int y = 0; y < gouraud.height(); ++y) {
        for (int x = 0; x < gouraud.width(); ++x) {
            if (gouraud.at(image::aov::coverage, x, y) == 0.0f) continue;
            const glm::ivec3 tri = triangles[static_cast<int>(gouraud.at(image::aov::primitiveId, x, y))];
            dvec3 p = rgb(gouraud, image::aov::position, x, y);
            // Barycentrics of p in the triangle's (x, y) plane: it lies in z = -3.
            dvec3 a = corners[tri[0]], b = corners[tri[1]], c = corners[tri[2]];
            double det = (b.x - a.x) * (c.y - a.y) - (c.x - a.x) * (b.y - a.y);
            double u = ((p.x - a.x) * (c.y - a.y) - (c.x - a.x) * (p.y - a.y)) / det;
            double v = ((b.x - a.x) * (p.y - a.y) - (p.x - a.x) * (b.y - a.y)) / det;
            double expected = (1 - u - v) * vertexSpecular(tri[0]) + u * vertexSpecular(tri[1]) + v * vertexSpecular(tri[2]);
            ASSERT_NEAR(gouraud.at("specular.R", x, y), expected, 2e-6) << x << "," << y;
            ASSERT_NEAR(flat.at("specular.R", x, y), vertexSpecular(tri[2]), 2e-6) << x << "," << y;
            spread = std::max(spread, std::abs(expected - vertexSpecular(tri[2])));
            ++checked;
        }
    }
    EXPECT_GT(checked, 10000u);
    EXPECT_GT(spread, 1e-3) << "the vertex values differ, so the test tells the modes apart";
}

// Phong's normal is the interpolated vertex normal, renormalized, after the inverse
// transpose of a non-uniform scale: on a finely tessellated ellipsoid it is unit
// length and within the tessellation's angle of the analytic normal.
TEST(TracerModes, PhongNormalsFollowTheInverseTranspose) {
    scenes::ParseOptions fine;
    fine.tessellationLevel = 48;
    scenes::Scene scene = parse(R"(
size 80 60
camera 0 0 10  0 0 0  0 1 0  30
maxdepth 1
directional 0 0 1  1 1 1
scale 2 0.5 1
sphere 0 0 0 1
)", fine);
    image::Frame f = render(scene, TraceShading::phong);
    std::size_t checked = 0;
    for (int y = 0; y < 60; ++y) {
        for (int x = 0; x < 80; ++x) {
            if (f.at(image::aov::coverage, x, y) == 0.0f) continue;
            dvec3 n = rgb(f, image::aov::normal, x, y);
            EXPECT_NEAR(glm::length(n), 1.0, 1e-6);
            dvec3 q = rgb(f, image::aov::position, x, y) - dvec3(0.0, 0.0, -10.0);
            dvec3 analytic = unit(dvec3(q.x / 4.0, q.y / 0.25, q.z));
            EXPECT_GT(glm::dot(n, analytic), std::cos(0.05)) << x << "," << y;
            ++checked;
        }
    }
    EXPECT_GT(checked, 200u);
}

// GL's `flat`: one value per triangle, the provoking vertex's.
TEST(TracerModes, FlatIsConstantPerTriangle) {
    scenes::Scene scene = scenes::parseSceneFile(catalog / "artifacts" / "highlight-smear.scene");
    image::Frame flat = render(scene, TraceShading::flat);
    std::map<float, float> valueOf;  // primID -> R
    std::size_t covered = 0;
    for (std::size_t p = 0; p < flat.pixelCount(); ++p) {
        if (flat.channel(image::aov::coverage)[p] == 0.0f) continue;
        ++covered;
        float id = flat.channel(image::aov::primitiveId)[p];
        float r = flat.channel("R")[p];
        auto [it, added] = valueOf.emplace(id, r);
        ASSERT_EQ(it->second, r) << "primID " << id;
    }
    EXPECT_GT(covered, 10000u);
    EXPECT_GT(valueOf.size(), 10u);
}

// Gouraud is linear inside a triangle (a weighted sum of three vertex values) and
// equals Phong at a vertex, where both evaluate the formula with the vertex's normal:
// highlight-smear.scene puts the highlight's peak exactly on the vertex facing the
// eye, which Gouraud then spreads across its triangles.
TEST(TracerModes, GouraudSpreadsAVertexHighlight) {
    scenes::Scene scene = scenes::parseSceneFile(catalog / "artifacts" / "highlight-smear.scene");
    image::Frame phong = render(scene, TraceShading::phong);
    image::Frame gouraud = render(scene, TraceShading::gouraud);
    auto countAbove = [](const image::Frame& f, float level) {
        std::size_t n = 0;
        for (float s : f.channel("specular.R")) n += s > level;
        return n;
    };
    EXPECT_GT(countAbove(phong, 0.5f), 50u);
    EXPECT_GT(countAbove(gouraud, 0.5f), 4 * countAbove(phong, 0.5f)) << "the highlight is smeared";
}

// ---------------------------------------------------------------------------------
// Effects: only when called for.

// A floor with a ball above it, lit straight from above (hw3: shadows are on). The
// camera looks at the floor point under the ball from the side.
std::string ballOverFloor(const std::string& extra) {
    return "size 120 90\ncamera 0 -4 4  0 0 0  0 1 1  40\nmaxdepth 1\n" + extra + R"(
directional 0 0 1  0.8 0.8 0.8
ambient 0.1 0.1 0.1
diffuse 0.5 0.5 0.5
vertex -3 -3 0
vertex +3 -3 0
vertex +3 +3 0
vertex -3 +3 0
tri 0 1 2
tri 0 2 3
sphere 0 0 1 0.4
)";
}

TEST(TracerEffects, ShadowsOnlyWhenCalledFor) {
    scenes::Scene shadowed = parse(ballOverFloor(""));
    scenes::Scene unshadowed = parse(ballOverFloor("shadows off\n"));
    ASSERT_TRUE(shadowed.effects.shadows);
    ASSERT_FALSE(unshadowed.effects.shadows);
    glm::ivec2 under = pixelOf(shadowed, glm::vec3(0, 0, 0));
    glm::ivec2 beside = pixelOf(shadowed, glm::vec3(1.5f, 0, 0));
    for (TraceShading mode : {TraceShading::exact, TraceShading::phong, TraceShading::gouraud, TraceShading::flat}) {
        SCOPED_TRACE(std::string(raytrace::toString(mode)));
        raytrace::TraceStats on, off, disallowed;
        image::Frame a = render(shadowed, mode, &on);
        image::Frame b = render(unshadowed, mode, &off);
        scenes::Effects noShadows{true, false, true, true};
        image::Frame c = render(shadowed, mode, &disallowed, 0, noShadows);
        ASSERT_EQ(a.at(image::aov::objectId, under.x, under.y), 0.0f) << "the floor is seen under the ball";
        EXPECT_EQ(a.at("diffuse.R", under.x, under.y), 0.0f) << "in the ball's shadow";
        EXPECT_NEAR(b.at("diffuse.R", under.x, under.y), 0.4f, 1e-6f) << "no shadows: lit";
        EXPECT_NEAR(c.at("diffuse.R", under.x, under.y), 0.4f, 1e-6f) << "shadows not allowed: lit";
        EXPECT_NEAR(a.at("diffuse.R", beside.x, beside.y), 0.4f, 1e-6f) << "beside the shadow: lit";
        EXPECT_TRUE(on.simulated.shadows);
        EXPECT_FALSE(off.simulated.shadows);
        EXPECT_FALSE(disallowed.simulated.shadows);
        EXPECT_GT(on.shadowRays, 0u);
        EXPECT_EQ(off.shadowRays, 0u);
        EXPECT_EQ(disallowed.shadowRays, 0u);
        EXPECT_EQ(a.metadata().at(std::string(image::aov::effectsKey)), "shadows");
        EXPECT_EQ(b.metadata().at(std::string(image::aov::effectsKey)), "none");
    }
}

// A point light shadows only with surfaces closer than itself: a ball above the light
// casts nothing on the floor below it, a ball between light and floor does.
TEST(TracerEffects, PointLightsAreOccludedOnlyBetweenPointAndLight) {
    auto scene = [](const char* ballHeight) {
        return parse(std::string("size 120 90\ncamera 0 -4 4  0 0 0  0 1 1  40\nmaxdepth 1\n") +
                     "point 0 0 1  1 1 1\ndiffuse 0.5 0.5 0.5\nambient 0 0 0\n"
                     "vertex -3 -3 0\nvertex +3 -3 0\nvertex +3 +3 0\nvertex -3 +3 0\ntri 0 1 2\ntri 0 2 3\n"
                     "sphere 0 0 " + ballHeight + " 0.2\n");
    };
    scenes::Scene above = scene("1.6");
    scenes::Scene between = scene("0.5");
    glm::ivec2 under = pixelOf(above, glm::vec3(0, 0, 0));
    image::Frame a = render(above, TraceShading::exact);
    image::Frame b = render(between, TraceShading::exact);
    ASSERT_EQ(a.at(image::aov::objectId, under.x, under.y), 0.0f);
    EXPECT_GT(a.at("diffuse.R", under.x, under.y), 0.4f);  // N.L ~ 1, d ~ 1, no attenuation: 0.5
    EXPECT_EQ(b.at("diffuse.R", under.x, under.y), 0.0f);
}

// On the lit side of a smooth sphere no point is falsely shadowed by its own surface
// (shadow acne): with shadows on, every pixel with N.L > 0.02 keeps its full diffuse.
TEST(TracerEffects, NoShadowAcne) {
    std::string text = std::string(sphereUnderDirectionalLight);
    text.replace(text.find("shadows off"), 11, "shadows on");
    scenes::ParseOptions fine;
    fine.tessellationLevel = 64;
    scenes::Scene withShadows = parse(text, fine);
    scenes::Scene without = parse(sphereUnderDirectionalLight, fine);
    for (TraceShading mode : {TraceShading::exact, TraceShading::phong}) {
        SCOPED_TRACE(std::string(raytrace::toString(mode)));
        image::Frame a = render(withShadows, mode);
        image::Frame b = render(without, mode);
        const dvec3 l = unit(dvec3(0, 0.6, 0.8));
        std::size_t lit = 0;
        for (int y = 0; y < a.height(); ++y) {
            for (int x = 0; x < a.width(); ++x) {
                if (a.at(image::aov::coverage, x, y) == 0.0f) continue;
                double nl = glm::dot(rgb(a, image::aov::normal, x, y), l);
                if (nl <= 0.02) continue;
                ++lit;
                ASSERT_EQ(a.at("diffuse.R", x, y), b.at("diffuse.R", x, y)) << x << "," << y;
            }
        }
        EXPECT_GT(lit, 2000u);
    }
}

// hw3 mirror reflection: a floor mirror (specular 0.5, nothing else) under an emissive
// ceiling seen only in the mirror: where the mirror ray meets the ceiling the floor
// shows 0.5 * 0.8 = 0.4. With maxdepth 1 the floor is black.
TEST(TracerEffects, MirrorReflectionWeightedBySpecular) {
    auto scene = [](int depth) {
        return parse("size 60 40\ncamera 0 -3 1  0 0 0  0 0 1  40\nmaxdepth " + std::to_string(depth) + R"(
ambient 0 0 0
specular 0.5 0.5 0.5
shininess 10
vertex -4 -4 0
vertex +4 -4 0
vertex +4 +4 0
vertex -4 +4 0
tri 0 1 2
tri 0 2 3
specular 0 0 0
emission 0.8 0.8 0.8
vertex -20 -20 3
vertex -20 +20 3
vertex +20 +20 3
vertex +20 -20 3
tri 4 5 6
tri 4 6 7
)");
    };
    scenes::Scene mirror = scene(2);
    scenes::Scene dull = scene(1);
    ASSERT_TRUE(mirror.effects.reflection);
    ASSERT_FALSE(dull.effects.reflection);
    raytrace::TraceStats stats, dullStats;
    image::Frame a = render(mirror, TraceShading::phong, &stats);
    image::Frame b = render(dull, TraceShading::phong, &dullStats);
    glm::ivec2 p = pixelOf(mirror, glm::vec3(0, 0, 0));
    ASSERT_EQ(a.at(image::aov::objectId, p.x, p.y), 0.0f) << "the floor";
    EXPECT_NEAR(a.at("R", p.x, p.y), 0.4f, 1e-6f);
    EXPECT_NEAR(a.at("specular.R", p.x, p.y), 0.4f, 1e-6f);  // the mirror term is in the specular layer
    EXPECT_EQ(b.at("R", p.x, p.y), 0.0f);
    // Every floor pixel casts one reflection ray (the ceiling has no specular color).
    std::size_t floor = 0;
    for (float id : a.channel(image::aov::objectId)) floor += id == 0.0f;
    EXPECT_EQ(stats.reflectionRays, floor);
    EXPECT_EQ(dullStats.reflectionRays, 0u);
    EXPECT_EQ(a.metadata().at(std::string(image::aov::effectsKey)), "shadows,reflection");
}

// ---------------------------------------------------------------------------------
// Ray counters, camera, clipping.

// An hw2 scene calls for no shadows and no reflection: only primary rays, one per
// pixel (covered or not: primaryRays is width * height).
TEST(TracerCounters, Hw2SceneCastsOnlyPrimaryRays) {
    scenes::Scene scene = scenes::parseSceneFile(catalog / "lecture" / "mytest3.scene");
    ASSERT_EQ(scene.dialect, scenes::Dialect::hw2);
    raytrace::TraceStats stats;
    image::Frame f = render(scene, TraceShading::phong, &stats);
    EXPECT_EQ(stats.primaryRays, static_cast<std::uint64_t>(scene.width) * scene.height);
    EXPECT_EQ(stats.shadowRays, 0u);
    EXPECT_EQ(stats.reflectionRays, 0u);
    EXPECT_GT(coveredPixels(f), 10000u);
    EXPECT_EQ(f.metadata().at(std::string(image::aov::engineKey)), "trace");
    EXPECT_EQ(f.metadata().at(std::string(image::aov::shadingKey)), "phong");
    EXPECT_EQ(f.metadata().at(std::string(raytrace::raysKey)),
              "primary=" + std::to_string(stats.primaryRays) + " shadow=0 reflection=0");
}

// With shadows and no reflection: one shadow ray per light per covered pixel.
TEST(TracerCounters, OneShadowRayPerLightPerShadedPoint) {
    scenes::Scene scene = parse(ballOverFloor("point 2 0 3  0.3 0.3 0.3\n"));
    ASSERT_EQ(scene.lights.size(), 2u);
    raytrace::TraceStats stats;
    image::Frame f = render(scene, TraceShading::exact, &stats);
    EXPECT_EQ(stats.primaryRays, 120u * 90u);
    EXPECT_EQ(stats.shadowRays, 2 * coveredPixels(f));
    EXPECT_EQ(stats.reflectionRays, 0u);
}

// GL clips at the near and far planes; so does the tracer. With the near plane past
// the front of a sphere, the centre pixel sees the inside of its back half; with the
// far plane before it, nothing.
TEST(TracerCamera, HitsOutsideTheDepthRangeAreDiscarded) {
    scenes::ParseOptions cutFront;
    cutFront.zNear = 5.0f;
    cutFront.zFar = 20.0f;
    for (TraceShading mode : {TraceShading::exact, TraceShading::phong}) {
        SCOPED_TRACE(std::string(raytrace::toString(mode)));
        image::Frame f = render(parse(sphereUnderDirectionalLight, cutFront), mode);
        EXPECT_NEAR(f.at(image::aov::depth, 50, 50), 6.0, 1e-4);
        scenes::ParseOptions tooNear;
        tooNear.zNear = 0.5f;
        tooNear.zFar = 3.5f;
        EXPECT_EQ(coveredPixels(render(parse(sphereUnderDirectionalLight, tooNear), mode)), 0u);
    }
}

// Row 0 is the top: a ball above the image centre shows in the upper half.
TEST(TracerCamera, RowZeroIsTheTop) {
    scenes::Scene scene = parse(R"(
size 40 40
camera 0 0 5  0 0 0  0 1 0  40
ambient 0.5 0.5 0.5
sphere 0 1 0 0.3
)");
    image::Frame f = render(scene, TraceShading::exact);
    glm::ivec2 p = pixelOf(scene, glm::vec3(0, 1, 0));
    EXPECT_LT(p.y, 20);
    EXPECT_EQ(f.at(image::aov::coverage, p.x, p.y), 1.0f);
    EXPECT_EQ(f.at(image::aov::coverage, p.x, 39 - p.y), 0.0f);
}

// A packet's lanes are the pixels of its 4 x 4 block, with the rays direction() gives
// them, and the lanes past the image's right and bottom edges are inactive: on a frame
// whose sides are not multiples of 4.
TEST(TracerCamera, BlockLanesAreTheirPixelsRays) {
    const scenes::Scene scene = parse(sphereUnderDirectionalLight);
    const int width = 13, height = 7;
    const raytrace::CameraRays camera(scene.camera, width, height);
    raytrace::PrimaryRays rays;
    for (int y0 = 0; y0 < height; y0 += 4) {
        for (int x0 = 0; x0 < width; x0 += 4) {
            camera.block(x0, y0, rays);
            for (int i = 0; i < raytrace::packetLanes; ++i) {
                const int x = x0 + i % 4, y = y0 + i / 4;
                const bool inside = x < width && y < height;
                ASSERT_EQ(rays.active.on[i] != 0, inside) << "pixel (" << x << ", " << y << ")";
                if (!inside) continue;
                const glm::vec3 expected = camera.direction(x, y);
                EXPECT_EQ(rays.direction.at(i), expected) << "pixel (" << x << ", " << y << ")";
            }
        }
    }
}

// Each pixel's samples land on that pixel: P lies on the pixel's own ray and Z is its
// depth, on a frame whose width ends in a partial strip and a partial packet (71 =
// 64 + 4 + 3 columns) and whose height ends in a partial packet (37 rows).
TEST(TracerCamera, EveryPixelsSamplesAreItsOwn) {
    scenes::Scene scene = parse(sphereUnderDirectionalLight);
    scene.width = 71;
    scene.height = 37;
    const raytrace::CameraRays camera(scene.camera, scene.width, scene.height);
    for (TraceShading mode : {TraceShading::phong, TraceShading::gouraud}) {
        SCOPED_TRACE(std::string(raytrace::toString(mode)));
        const image::Frame f = render(scene, mode);
        std::size_t hits = 0;
        for (int y = 0; y < scene.height; ++y) {
            for (int x = 0; x < scene.width; ++x) {
                const glm::vec3 p(f.at("P.X", x, y), f.at("P.Y", x, y), f.at("P.Z", x, y));
                if (f.at(image::aov::coverage, x, y) == 0.0f) {
                    ASSERT_EQ(f.at(image::aov::primitiveId, x, y), image::aov::noId) << x << ", " << y;
                    continue;
                }
                ++hits;
                // P = t d from the eye, d.z = -1: t = -P.z, and P.x is exactly t d.x.
                const glm::vec3 d = camera.direction(x, y);
                ASSERT_EQ(f.at(image::aov::depth, x, y), -p.z) << x << ", " << y;
                ASSERT_EQ(p.x, -p.z * d.x) << x << ", " << y;
                ASSERT_EQ(p.y, -p.z * d.y) << x << ", " << y;
            }
        }
        EXPECT_GT(hits, 100u);  // the sphere covers part of the frame, not none of it
        EXPECT_LT(hits, static_cast<std::size_t>(scene.width * scene.height));
    }
}

// ---------------------------------------------------------------------------------
// Determinism: bit-identical across runs and thread counts.

void expectIdentical(const image::Frame& a, const image::Frame& b) {
    ASSERT_EQ(a.channelNames(), b.channelNames());
    for (const std::string& name : a.channelNames()) {
        auto x = a.channel(name), y = b.channel(name);
        ASSERT_EQ(std::memcmp(x.data(), y.data(), x.size_bytes()), 0) << "channel " << name << " differs";
    }
}

TEST(TracerDeterminism, BitIdenticalAcrossRunsAndThreadCounts) {
    // Shadows, reflection, ellipsoids, a point light: every path of the tracer.
    scenes::Scene scene = parse(R"(
size 130 97
camera 0 -4 3  0 0 0.3  0 0 1  45
maxdepth 4
point 1 -1 3  0.8 0.8 0.8
directional -0.3 -0.5 1  0.3 0.3 0.4
ambient 0.05 0.05 0.05
diffuse 0.4 0.4 0.4
specular 0.4 0.4 0.4
shininess 30
vertex -3 -3 0
vertex +3 -3 0
vertex +3 +3 0
vertex -3 +3 0
tri 0 1 2
tri 0 2 3
diffuse 0.6 0.2 0.2
pushTransform
translate -0.6 0 0.5
scale 0.5 0.3 0.5
sphere 0 0 0 1
popTransform
diffuse 0.2 0.6 0.2
sphere 0.7 0.3 0.45 0.45
)");
    ASSERT_TRUE(scene.effects.shadows && scene.effects.reflection);
    for (TraceShading mode : {TraceShading::exact, TraceShading::phong, TraceShading::gouraud, TraceShading::flat}) {
        SCOPED_TRACE(std::string(raytrace::toString(mode)));
        raytrace::TraceStats s1, s2, s3;
        image::Frame one = render(scene, mode, &s1, 1);
        image::Frame two = render(scene, mode, &s2, 2);
        image::Frame again = render(scene, mode, &s3, 2);
        EXPECT_GT(coveredPixels(one), 5000u);
        EXPECT_GT(s1.reflectionRays, 0u);
        expectIdentical(one, two);
        expectIdentical(two, again);
        EXPECT_EQ(s1.shadowRays, s2.shadowRays);
        EXPECT_EQ(s1.reflectionRays, s2.reflectionRays);
    }
}

// A mesh big enough for Embree to build its BVH in parallel (230k triangles): the
// tree, and so which of two triangles sharing an edge a ray reports, must not depend
// on the number of build threads either.
TEST(TracerDeterminism, BitIdenticalOnALargeMeshAcrossThreadCounts) {
    scenes::ParseOptions dense;
    dense.tessellationLevel = 120;
    dense.width = 256;
    dense.height = 256;
    scenes::Scene scene = parse(sphereUnderDirectionalLight, dense);
    ASSERT_GT(scene.triangleCount(), 200000u);
    image::Frame one = render(scene, TraceShading::phong, nullptr, 1);
    image::Frame two = render(scene, TraceShading::phong, nullptr, 2);
    EXPECT_GT(coveredPixels(one), 10000u);
    expectIdentical(one, two);
}

// A reused frame is overwritten completely: rendering into a frame holding another
// scene's pixels gives the fresh frame's bits.
TEST(TracerDeterminism, RenderIntoAReusedFrame) {
    scenes::Scene scene = parse(sphereUnderDirectionalLight);
    raytrace::TraceOptions options;
    raytrace::Tracer tracer(scene, options);
    image::Frame fresh = tracer.render();
    image::Frame reused = image::aov::makeRenderFrame(scene.width, scene.height);
    for (const std::string& name : reused.channelNames()) {
        for (float& v : reused.channel(name)) v = 7.0f;
    }
    tracer.render(reused);
    expectIdentical(fresh, reused);
    image::Frame wrongSize = image::aov::makeRenderFrame(10, 10);
    EXPECT_THROW(tracer.render(wrongSize), std::invalid_argument);
}

// A tracer limits its own threads without limiting anyone else's: with a one-thread
// tracer alive, a two-slot TBB arena in the same process still runs two tasks at once.
// (Embree's "threads=N" device option installs a process-wide tbb::global_control.)
TEST(TracerApi, ThreadLimitIsNotProcessWide) {
    if (std::thread::hardware_concurrency() < 2) GTEST_SKIP() << "needs two hardware threads";
    raytrace::TraceOptions options;
    options.threads = 1;
    raytrace::Tracer tracer(parse(sphereUnderDirectionalLight), options);
    tracer.render();
    std::atomic<int> running{0};
    std::atomic<bool> overlapped{false};
    tbb::task_arena arena(2);
    arena.execute([&] {
        tbb::parallel_for(tbb::blocked_range<int>(0, 2, 1), [&](const tbb::blocked_range<int>&) {
            // Each task waits (up to 5 s) for the other to be running too; tasks run
            // one after the other never see each other.
            ++running;
            auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(5);
            while (running.load() < 2 && std::chrono::steady_clock::now() < deadline) std::this_thread::yield();
            if (running.load() >= 2) overlapped = true;
            --running;
        }, tbb::simple_partitioner());
    });
    EXPECT_TRUE(overlapped.load()) << "the two tasks never ran at the same time";
}

TEST(TracerApi, ShadingNamesRoundTrip) {
    for (TraceShading mode : {TraceShading::flat, TraceShading::gouraud, TraceShading::phong, TraceShading::exact}) {
        EXPECT_EQ(raytrace::parseTraceShading(raytrace::toString(mode)), mode);
    }
    EXPECT_FALSE(raytrace::parseTraceShading("Phong").has_value());
    EXPECT_FALSE(raytrace::parseTraceShading("").has_value());
}

// ---------------------------------------------------------------------------------
// Renders to look at: written to $TMPDIR/shadecheck-tracer/*.png. Each must show
// something: a fair share of covered pixels and some bright ones.
TEST(TracerImages, WritePngsToLookAt) {
    std::filesystem::path out = std::filesystem::temp_directory_path() / "shadecheck-tracer";
    std::filesystem::create_directories(out);
    struct Case {
        std::filesystem::path scene;
        TraceShading mode;
        std::string name;
    };
    std::vector<Case> cases = {
        {catalog / "lecture" / "mytest3.scene", TraceShading::phong, "mytest3-phong"},
        {catalog / "lecture" / "mytest3.scene", TraceShading::gouraud, "mytest3-gouraud"},
        {catalog / "artifacts" / "missed-highlight.scene", TraceShading::phong, "missed-highlight-phong"},
        {catalog / "artifacts" / "missed-highlight.scene", TraceShading::gouraud, "missed-highlight-gouraud"},
        {catalog / "artifacts" / "highlight-smear.scene", TraceShading::phong, "highlight-smear-phong"},
        {catalog / "artifacts" / "highlight-smear.scene", TraceShading::gouraud, "highlight-smear-gouraud"},
        {catalog / "artifacts" / "highlight-smear.scene", TraceShading::flat, "highlight-smear-flat"},
        {catalog / "analytic" / "spot-on-quad.scene", TraceShading::phong, "spot-on-quad-phong"},
        {catalog / "analytic" / "sphere-point-attenuation.scene", TraceShading::exact, "sphere-point-attenuation-exact"},
    };
    std::filesystem::path course = std::filesystem::path(SHADECHECK_SOURCE_DIR) / ".." / "shared" / "conformance" / "cse167";
    if (const char* dir = std::getenv("SHADECHECK_CONFORMANCE_DIR")) course = dir;
    if (std::filesystem::is_directory(course)) {
        for (const char* name : {"scene1", "scene4-ambient", "scene4-specular"}) {
            cases.push_back({course / (std::string(name) + ".test"), TraceShading::exact, std::string(name) + "-exact"});
        }
    }
    for (const Case& c : cases) {
        SCOPED_TRACE(c.name);
        image::Frame f = render(scenes::parseSceneFile(c.scene), c.mode);
        image::writePng(f, out / (c.name + ".png"));
        EXPECT_GT(coveredPixels(f), f.pixelCount() / 20);
        EXPECT_GT(std::max({maxOf(f, "R"), maxOf(f, "G"), maxOf(f, "B")}), 0.3f);
    }
}

}  // namespace
