// Tests of raster/: the GL pipeline against the C++ compile of the same formula, pixel
// by pixel; the flat and Gouraud interpolation rules; ids, coverage and background;
// determinism across runs and llvmpipe thread counts; and the shipped scenes (written
// as PNGs to $TMPDIR/shadecheck-raster for looking at).
#include "raster/raster_renderer.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include <sys/wait.h>
#include <unistd.h>

#include "image/aov.h"
#include "image/png_io.h"
#include "raster/formula_probe.h"
#include "raster/gl_context.h"
#include "raster/program.h"
#include "raster/shader_source.h"
#include "raster/uniform_layout.h"
#include "scenes/light_order.h"
#include "scenes/parser.h"
#include "shading/shading.h"
#include "support/frame_bytes.h"
#include "support/same_bits.h"

namespace {

using shadecheck::test_support::frameBytes;
using shadecheck::test_support::sameBits;

namespace aov = shadecheck::image::aov;
namespace raster = shadecheck::raster;
namespace scenes = shadecheck::scenes;
namespace sh = shadecheck::shading;
using glm::dvec3;
using glm::dvec4;
using glm::vec3;
using shadecheck::image::Frame;
using scenes::ShadingMode;

constexpr double kEps = 0x1p-24;  // float's unit roundoff
const std::filesystem::path kSource = SHADECHECK_SOURCE_DIR;

scenes::Scene parse(const std::string& text) {
    return scenes::parseSceneText(text, "test.scene", kSource);
}

raster::RasterRenderer& renderer() {
    static raster::RasterRenderer instance;  // the GL context is process-wide anyway
    return instance;
}

std::filesystem::path pngDirectory() {
    std::filesystem::path dir = std::filesystem::temp_directory_path() / "shadecheck-raster";
    std::filesystem::create_directories(dir);
    return dir;
}

// Reads one pixel of a layer: (x, y), row 0 at the top.
struct Pixels {
    const Frame& frame;
    float at(std::string_view channel, int x, int y) const {
        return frame.channel(channel)[static_cast<std::size_t>(y) * frame.width() + x];
    }
    vec3 at(const std::array<std::string_view, 3>& layer, int x, int y) const {
        return vec3(at(layer[0], x, y), at(layer[1], x, y), at(layer[2], x, y));
    }
    bool covered(int x, int y) const { return at(aov::coverage, x, y) == 1.0f; }
    int object(int x, int y) const { return static_cast<int>(at(aov::objectId, x, y)); }
    int primitive(int x, int y) const { return static_cast<int>(at(aov::primitiveId, x, y)); }
};

double maxAbs(vec3 v) { return std::max({std::abs(v.x), std::abs(v.y), std::abs(v.z)}); }

// ---------------------------------------------------------------------------------
// The C++ side: the same formula at a point, summed over the lights in the order both
// engines sum them (scenes/light_order.h), each light's sample as the shader picks it
// (raster/shaders/lighting.glsl), composed here from shading/shading.h.
struct Shaded {
    vec3 ambient{0.0f}, diffuse{0.0f}, specular{0.0f}, color{0.0f};
};

Shaded shade(const scenes::Scene& scene, const scenes::Material& m, vec3 position, vec3 normal) {
    const vec3 toEye = glm::normalize(-position);
    const bool attenuated = scene.effects.attenuation;
    sh::LightTerms total = sh::noLight();
    for (std::size_t index : scenes::lightSumOrder(scene.lights)) {
        const scenes::Light& light = scene.lights[index];
        sh::LightSample sample;
        switch (light.type) {
            case scenes::LightType::directional: sample = sh::directionalLight(light.direction, light.color); break;
            case scenes::LightType::point:
                sample = attenuated ? sh::attenuatedPointLight(light.position, light.color, light.attenuation, position)
                                    : sh::pointLight(light.position, light.color, position);
                break;
            case scenes::LightType::spot:
                sample = attenuated ? sh::spotLight(light.position, light.direction, light.spotCosCutoff(),
                                                    light.spotExponent, light.color, light.attenuation, position)
                                    : sh::unattenuatedSpotLight(light.position, light.direction, light.spotCosCutoff(),
                                                                light.spotExponent, light.color, position);
                break;
        }
        total = sh::addLight(total, sample, normal, toEye, m.diffuse, m.specular, m.shininess);
    }
    Shaded s;
    s.ambient = sh::shadedColor(m.ambient, m.emission, sh::noLight());
    s.diffuse = total.diffuse;
    s.specular = total.specular;
    s.color = sh::shadedColor(m.ambient, m.emission, total);
    return s;
}

// How far the GLSL compile may be from the C++ compile for the same inputs, per
// channel, from the formula probe (docs/PRECISION.md, "GLSL on llvmpipe against C++
// and double"): GLSL vs C++ measured at most 6ε of A for a diffuse term and 3.0e-7 s
// of A for a specular one (A = light color x material color); E = normalize(-P),
// computed by each side, adds up to 3ε to N.H, so up to 1.8e-7 s more. The bound is
// twice that: A_d 12ε + A_s (1e-6 + 1e-6 s) summed over the lights, plus 4ε of the
// color for the sums.
double formulaBound(const scenes::Scene& scene, const scenes::Material& m) {
    double bound = 4.0 * kEps * (maxAbs(m.ambient + m.emission) + 1.0);
    for (const scenes::Light& light : scene.lights) {
        const double color = maxAbs(light.color);  // attenuation and spot only shrink A
        bound += color * maxAbs(m.diffuse) * 12.0 * kEps;
        bound += color * maxAbs(m.specular) * (1e-6 + 1e-6 * m.shininess);
    }
    return bound;
}

// The object's vertex as the vertex shader sees it: eye-space position and unit
// normal (C++ float, with raster's own matrices).
struct EyeVertex {
    vec3 position, normal, rawNormal;  // rawNormal: normalMatrix * n, not normalized
};
EyeVertex eyeVertex(const scenes::Scene& scene, const scenes::Object& object, std::uint32_t index) {
    const raster::ObjectUniforms u = raster::objectUniforms(scene.camera, object);
    const glm::mat3 normalMatrix(vec3(u.normalMatrix[0]), vec3(u.normalMatrix[1]), vec3(u.normalMatrix[2]));
    EyeVertex v;
    v.position = vec3(u.modelView * glm::vec4(object.mesh.positions[index], 1.0f));
    v.rawNormal = normalMatrix * object.mesh.normals[index];
    v.normal = glm::normalize(v.rawNormal);
    return v;
}

// A triangle on screen, in double: GL window coordinates (origin bottom left, pixel
// centres at half integers) and clip w of its three vertices.
struct ScreenTriangle {
    glm::dvec2 window[3];
    double w[3];
    double depth[3];  // NDC z
};
ScreenTriangle screenTriangle(const scenes::Scene& scene, const scenes::Object& object, glm::uvec3 triangle) {
    ScreenTriangle t;
    const glm::dmat4 mvp = glm::dmat4(scene.camera.projection) * glm::dmat4(scene.camera.view) *
                           glm::dmat4(object.model);
    for (int k = 0; k < 3; ++k) {
        const dvec4 clip = mvp * dvec4(dvec3(object.mesh.positions[triangle[k]]), 1.0);
        t.window[k] = glm::dvec2((clip.x / clip.w + 1.0) * 0.5 * scene.width, (clip.y / clip.w + 1.0) * 0.5 * scene.height);
        t.w[k] = clip.w;
        t.depth[k] = clip.z / clip.w;
    }
    return t;
}

// Screen-space barycentrics of a point (edge functions; the area's sign cancels).
glm::dvec3 screenBarycentrics(const ScreenTriangle& t, glm::dvec2 p) {
    auto edge = [](glm::dvec2 a, glm::dvec2 b, glm::dvec2 c) { return (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x); };
    const double area = edge(t.window[0], t.window[1], t.window[2]);
    return glm::dvec3(edge(t.window[1], t.window[2], p), edge(t.window[2], t.window[0], p),
                      edge(t.window[0], t.window[1], p)) / area;
}

// GL's `smooth`: perspective-correct weights b_i = (λ_i / w_i) / Σ λ_j / w_j.
glm::dvec3 perspectiveWeights(const ScreenTriangle& t, glm::dvec3 lambda) {
    const glm::dvec3 q(lambda.x / t.w[0], lambda.y / t.w[1], lambda.z / t.w[2]);
    return q / (q.x + q.y + q.z);
}

// The GL window coordinates of the centre of frame pixel (x, y), row 0 at the top.
glm::dvec2 pixelCentre(const Frame& frame, int x, int y) {
    return glm::dvec2(x + 0.5, (frame.height() - 1 - y) + 0.5);
}

dvec3 interpolate(glm::dvec3 b, vec3 a0, vec3 a1, vec3 a2) {
    return b.x * dvec3(a0) + b.y * dvec3(a1) + b.z * dvec3(a2);
}

// ---------------------------------------------------------------------------------
// The context and the shaders.

TEST(RasterContext, IsCoreProfileOnLlvmpipe) {
    const raster::GlContextInfo& info = raster::ensureGlContext();
    EXPECT_NE(info.renderer.find("llvmpipe"), std::string::npos) << info.renderer;
    EXPECT_NE(info.version.find("Core Profile"), std::string::npos) << info.version;
    int major = 0, minor = 0;
    ASSERT_EQ(std::sscanf(info.version.c_str(), "%d.%d", &major, &minor), 2) << info.version;
    EXPECT_GE(major * 10 + minor, 33) << info.version;
    EXPECT_GE(info.maxDrawBuffers, 6);
    EXPECT_EQ(&raster::ensureGlContext(), &info) << "one context per process";
}

std::string readFile(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
}

// The programs are compiled from the formula file itself: its text, byte for byte, is
// inside every surface program's source (embedded by CMake, not copied by hand).
TEST(RasterShaders, EmbedTheFormulaFileVerbatim) {
    const std::string formulas = readFile(kSource / "shading/blinn_phong.glsl");
    ASSERT_GT(formulas.size(), 1000u);
    for (raster::ProgramKind kind : {raster::ProgramKind::flat, raster::ProgramKind::gouraud, raster::ProgramKind::phong}) {
        raster::ProgramKey key;
        key.kind = kind;
        key.pointLights = 1;
        const raster::StageSources sources = raster::surfaceSources(key);
        EXPECT_NE(sources.vertex.text().find(formulas), std::string::npos) << raster::describe(key);
        EXPECT_NE(sources.fragment.text().find(formulas), std::string::npos) << raster::describe(key);
        EXPECT_EQ(sources.vertex.text().rfind("#version 330 core\n", 0), 0u) << "GLSL 3.30 core, first line";
    }
}

// A compile error carries the driver's message and the file, line and text it names.
TEST(RasterShaders, CompileErrorsNameTheSourceLine) {
    raster::FormulaProbe probe;
    const raster::ProbeKernel broken{"broken-kernel",
                                     "void probeKernel(vec4 inputs[PROBE_INPUTS], out vec4 outputs[PROBE_OUTPUTS]) {\n"
                                     "    outputs[0] = inputs[0];\n"
                                     "    outputs[0].x = notAFunction(inputs[0].y);\n"
                                     "}\n",
                                     1, 1};
    const std::vector<glm::vec4> inputs(4, glm::vec4(1.0f));
    try {
        probe.evaluate(broken, inputs);
        FAIL() << "a broken kernel compiled";
    } catch (const raster::ShaderError& error) {
        const std::string what = error.what();
        EXPECT_NE(what.find("notAFunction"), std::string::npos) << what;  // the driver's log
        EXPECT_NE(what.find("at broken-kernel:3:     outputs[0].x = notAFunction(inputs[0].y);"), std::string::npos)
            << what;
    }
}

// One program per specialisation, built once: the counts of each light kind and the
// attenuation flag pick it; a scene with no spot lights gets a program without them.
TEST(RasterShaders, ProgramsAreSpecialisedPerSceneAndCached) {
    const std::string camera = "size 32 32\ncamera 0 0 3 0 0 0 0 1 0 45\nmaxdepth 1\nshadows off\n";
    const std::string quad = "diffuse 0.5 0.5 0.5\nvertex -1 -1 0\nvertex 1 -1 0\nvertex 1 1 0\ntri 0 1 2\n";
    const scenes::Scene oneDirectional = parse(camera + "directional 0 0 1 1 1 1\n" + quad);
    const scenes::Scene twoPoints = parse(camera + "point 0 0 1 1 1 1\npoint 1 0 1 1 1 1\n" + quad);
    const scenes::Scene attenuated = parse(camera + "attenuation 1 0.5 0\npoint 0 0 1 1 1 1\npoint 1 0 1 1 1 1\n" + quad);
    const scenes::Scene spot = parse(camera + "spot 0 0 2 0 0 -1 30 2 1 1 1\n" + quad);

    // No light at all: every loop is compiled out and the color is ambient + emission.
    const scenes::Scene dark = parse(camera + "ambient 0.25 0.5 0.125\n" + quad);
    const Frame ambientOnly = renderer().render(dark, ShadingMode::phong);
    const std::span<const float> green = ambientOnly.channel(aov::color[1]);
    EXPECT_EQ(*std::max_element(green.begin(), green.end()), 0.5f);
    EXPECT_EQ(raster::programKeyFor(dark, raster::ProgramKind::phong).directionalLights, 0);

    raster::RasterRenderer r;
    r.render(oneDirectional, ShadingMode::phong);
    EXPECT_EQ(r.programCount(), 1u);
    r.render(oneDirectional, ShadingMode::phong);
    EXPECT_EQ(r.programCount(), 1u) << "the same specialisation is built once";
    r.render(oneDirectional, ShadingMode::gouraud);
    r.render(twoPoints, ShadingMode::phong);
    r.render(attenuated, ShadingMode::phong);
    r.render(spot, ShadingMode::flat);
    EXPECT_EQ(r.programCount(), 5u);

    const raster::ProgramKey key = raster::programKeyFor(twoPoints, raster::ProgramKind::phong);
    EXPECT_EQ(key.pointLights, 2);
    EXPECT_EQ(key.directionalLights + key.spotLights, 0);
    EXPECT_FALSE(key.attenuation);
    EXPECT_TRUE(raster::programKeyFor(attenuated, raster::ProgramKind::phong).attenuation);
    EXPECT_EQ(raster::programKeyFor(spot, raster::ProgramKind::flat).spotLights, 1);
    const std::string text = raster::surfaceSources(key).fragment.text();
    EXPECT_NE(text.find("#define POINT_LIGHTS 2\n"), std::string::npos);
    EXPECT_NE(text.find("#define SPOT_LIGHTS 0\n"), std::string::npos);
    EXPECT_NE(text.find("#define ATTENUATION 0\n"), std::string::npos);
}

// ---------------------------------------------------------------------------------
// Phong: a full-screen quad under a directional light, every pixel against C++.

std::string fullScreenQuad(float shininess) {
    return "size 96 72\n"
           "camera 0.3 -0.4 3  0 0 0  0 1 0  45\n"
           "maxdepth 1\nshadows off\n"
           "directional 0.2 0.5 1   0.9 0.8 0.7\n"
           "ambient 0.05 0.04 0.03\nemission 0.01 0 0.02\n"
           "diffuse 0.5 0.4 0.3\nspecular 0.6 0.7 0.8\n"
           "shininess " + std::to_string(shininess) + "\n"
           "vertex -4 -4 0\nvertex 4 -4 0\nvertex 4 4 0\nvertex -4 4 0\n"
           "tri 0 1 2\ntri 0 2 3\n";
}

class RasterPhongQuad : public ::testing::TestWithParam<float> {};

TEST_P(RasterPhongQuad, EveryPixelEqualsTheCppFormula) {
    const float shininess = GetParam();
    const scenes::Scene scene = parse(fullScreenQuad(shininess));
    const Frame frame = renderer().render(scene, ShadingMode::phong);
    const Pixels px{frame};
    const scenes::Object& quad = scene.objects.at(0);
    const scenes::Material& m = quad.material;

    // (a) The formula alone: C++ at the GL's own P and N (its AOV layers hold exactly
    // the floats the fragment shader shaded with) against the GL color. Bound: the
    // probe's GLSL vs C++ (formulaBound).
    const double bound = formulaBound(scene, m);
    // (b) The whole pipeline: C++ at the true surface point under the pixel centre
    // (the ray through it, from the inverse projection, meets the plane z = 0) with
    // the true normal. Bound: PLATFORM_FACTS "Agreement", 1e-5 + 5e-7 s for lights and
    // materials of 1 (GL's interpolation of P included), scaled by A.
    const double agreement = (1e-5 + 5e-7 * shininess) * maxAbs(scene.lights[0].color) *
                             std::max(maxAbs(m.diffuse), maxAbs(m.specular)) * 2.0;
    const glm::dmat4 view(scene.camera.view);
    const dvec3 planePoint = dvec3(view * dvec4(0, 0, 0, 1));
    const dvec3 planeNormal = glm::normalize(dvec3(glm::transpose(glm::inverse(glm::dmat3(view))) * dvec3(0, 0, 1)));
    const glm::dmat4 projection(scene.camera.projection);

    double worstFormula = 0.0, worstPipeline = 0.0, maxSpecular = 0.0, minSpecular = 1e30;
    for (int y = 0; y < frame.height(); ++y) {
        for (int x = 0; x < frame.width(); ++x) {
            ASSERT_TRUE(px.covered(x, y)) << "the quad fills the screen; pixel " << x << "," << y;
            const vec3 p = px.at(aov::position, x, y);
            const vec3 n = px.at(aov::normal, x, y);
            const Shaded c = shade(scene, m, p, n);
            const vec3 gl = px.at(aov::color, x, y);
            const double formula = std::max({maxAbs(gl - c.color), maxAbs(px.at(aov::diffuse, x, y) - c.diffuse),
                                             maxAbs(px.at(aov::specular, x, y) - c.specular)});
            worstFormula = std::max(worstFormula, formula);
            ASSERT_LE(formula, bound) << "pixel " << x << "," << y << " at shininess " << shininess;

            const glm::dvec2 ndc = pixelCentre(frame, x, y) / glm::dvec2(frame.width(), frame.height()) * 2.0 - 1.0;
            const dvec3 ray = glm::normalize(dvec3(ndc.x / projection[0][0], ndc.y / projection[1][1], -1.0));
            const double t = glm::dot(planePoint, planeNormal) / glm::dot(ray, planeNormal);
            const Shaded exact = shade(scene, m, vec3(ray * t), vec3(planeNormal));
            const double pipeline = maxAbs(gl - exact.color);
            worstPipeline = std::max(worstPipeline, pipeline);
            ASSERT_LE(pipeline, agreement) << "pixel " << x << "," << y << " at shininess " << shininess;
            ASSERT_LE(glm::length(dvec3(p) - ray * t), 1e-5 * t) << "P at pixel " << x << "," << y;
            maxSpecular = std::max(maxSpecular, maxAbs(c.specular));
            minSpecular = std::min(minSpecular, maxAbs(c.specular));
        }
    }
    std::printf("[ measured ] phong quad, s = %g: GLSL vs C++ at GL's P, N %.3g (bound %.3g); "
                "vs the true surface %.3g (bound %.3g)\n",
                shininess, worstFormula, bound, worstPipeline, agreement);
    // Not a flat image: the highlight varies across the quad.
    EXPECT_GT(maxSpecular - minSpecular, 0.01);
}

INSTANTIATE_TEST_SUITE_P(Shininess, RasterPhongQuad, ::testing::Values(10.0f, 100.0f, 1000.0f));

// The same check, the formula against the GL's own P and N, on every covered pixel of
// the catalog's scenes: together they take every specialisation (directional, point,
// spot, attenuation on and off) through the pipeline.
TEST(RasterPhong, CatalogScenesEqualTheCppFormulaAtEveryPixel) {
    std::vector<std::pair<std::string, scenes::Scene>> cases;
    for (const char* name : {"analytic/quad-directional.scene", "analytic/sphere-point-attenuation.scene",
                             "analytic/spot-on-quad.scene", "lecture/mytest3.scene"}) {
        cases.emplace_back(name, scenes::parseSceneFile(kSource / "scenes/catalog" / name));
    }
    // A spot and a point light without attenuation: the shader's spot then skips the
    // attenuation term (lighting.glsl), and C++ here calls spotLight with (1, 0, 0).
    cases.emplace_back("spot and point, no attenuation",
                       parse("size 100 100\ncamera 0 -3 3  0 0 0  0 1 1  45\nmaxdepth 1\nshadows off\n"
                             "spot 0.3 0 1.5  0 0 -1  30 4  1.2 1.2 1.2\npoint -1 -1 1  0.3 0.3 0.6\n"
                             "diffuse 0.6 0.6 0.6\nspecular 0.3 0.3 0.3\nshininess 40\n"
                             "vertex -2 -2 0\nvertex 2 -2 0\nvertex 2 2 0\nvertex -2 2 0\ntri 0 1 2\ntri 0 2 3\n"));
    ASSERT_FALSE(cases.back().second.effects.attenuation);
    for (const auto& [name, scene] : cases) {
        const Frame frame = renderer().render(scene, ShadingMode::phong);
        const Pixels px{frame};
        std::size_t covered = 0;
        double worst = 0.0;
        for (int y = 0; y < frame.height(); ++y) {
            for (int x = 0; x < frame.width(); ++x) {
                if (!px.covered(x, y)) continue;
                ++covered;
                const scenes::Object& object = scene.objects.at(px.object(x, y));
                const Shaded c = shade(scene, object.material, px.at(aov::position, x, y), px.at(aov::normal, x, y));
                const double error = maxAbs(px.at(aov::color, x, y) - c.color);
                worst = std::max(worst, error);
                ASSERT_LE(error, formulaBound(scene, object.material)) << name << " pixel " << x << "," << y;
            }
        }
        EXPECT_GT(covered, frame.pixelCount() / 20) << name;
        std::printf("[ measured ] %s: GLSL vs C++ at GL's P, N: %.3g over %zu pixels\n", name.c_str(), worst, covered);
    }
}

// Normals go to eye space by the inverse transpose of the modelview. An ellipsoid (a
// finely tessellated unit sphere under a non-uniform scale and a rotation): at each
// pixel, the N layer must be the ellipsoid's normal at the P layer's point, which is
// the inverse transpose applied to the object-space normal there (radial: P in object
// space, normalized). Checked independently of raster's own matrices, in double.
TEST(RasterPhong, NormalsUseTheInverseTransposeOfTheModelview) {
    const scenes::Scene scene = parse(
        "size 120 120\ncamera 0 -4 1  0 0 0  0 0 1  35\n"
        "light 0.3 -1 0.5 0  1 1 1 1\ndiffuse 0.5 0.5 0.5 1\n"
        "tessellation 48\nrotate 0 0 1 30\nscale 1.6 1 0.6\nsphere 1\n");
    const Frame frame = renderer().render(scene, ShadingMode::phong);
    const Pixels px{frame};
    const glm::dmat4 modelView = glm::dmat4(scene.camera.view) * glm::dmat4(scene.objects.at(0).model);
    const glm::dmat4 toObject = glm::inverse(modelView);
    const glm::dmat3 inverseTranspose = glm::transpose(glm::inverse(glm::dmat3(modelView)));
    double worst = 0.0;
    std::size_t covered = 0, modelviewWouldFail = 0;
    for (int y = 0; y < frame.height(); ++y) {
        for (int x = 0; x < frame.width(); ++x) {
            if (!px.covered(x, y)) continue;
            ++covered;
            const dvec3 objectPoint = dvec3(toObject * dvec4(dvec3(px.at(aov::position, x, y)), 1.0));
            const dvec3 objectNormal = glm::normalize(objectPoint);
            const dvec3 expected = glm::normalize(inverseTranspose * objectNormal);
            const dvec3 gl(px.at(aov::normal, x, y));
            // Exact, not approximate: the sphere's vertex normals are its vertex
            // positions, so the interpolated normal is parallel to the interpolated
            // point, and normalize(P) in object space is what the shader had. What is
            // left is float interpolation, under 3e-6 (PLATFORM_FACTS "Agreement").
            const double error = glm::length(gl - expected);
            worst = std::max(worst, error);
            ASSERT_LE(error, 1e-5) << "pixel " << x << "," << y;
            const dvec3 wrong = glm::normalize(glm::dmat3(modelView) * objectNormal);
            if (glm::length(gl - wrong) > 0.05) ++modelviewWouldFail;
        }
    }
    std::printf("[ measured ] ellipsoid normals: %zu pixels, within %.3g of the inverse transpose's\n", covered, worst);
    EXPECT_GT(covered, frame.pixelCount() / 5);
    EXPECT_GT(modelviewWouldFail, covered / 2) << "the scene does not tell the modelview from its inverse transpose";
}

// ---------------------------------------------------------------------------------
// Flat and Gouraud: per-vertex shading, then the provoking vertex or interpolation.

// A coarse sphere over a strongly receding floor, two lights: large triangles seen in
// perspective, so that screen-linear interpolation would be visibly wrong.
const char* kVertexLitScene =
    "size 160 120\n"
    "camera 0 -3 1.2  0 0 0.2  0 0 1  50\n"
    "light 0.4 -0.3 1 0   0.8 0.7 0.6 1\n"
    "light -0.5 -0.8 0.6 1   0.5 0.6 0.9 1\n"
    "ambient 0.04 0.04 0.04 1\n"
    "diffuse 0.6 0.6 0.6 1\nspecular 0.3 0.3 0.3 1\nshininess 5\n"
    "pushTransform\nscale 6 6 0.1\ncube 1\npopTransform\n"
    "diffuse 0.7 0.3 0.2 1\nspecular 0.8 0.8 0.8 1\nshininess 30\n"
    "tessellation 3\n"
    "pushTransform\ntranslate 0 0 0.5\nsphere 0.6\npopTransform\n";

// The C++ vertex values of one of the object's vertices.
Shaded vertexValue(const scenes::Scene& scene, const scenes::Object& object, std::uint32_t index) {
    const EyeVertex v = eyeVertex(scene, object, index);
    return shade(scene, object.material, v.position, v.normal);
}

// The vertex values' bound: the formula's (formulaBound) plus what a different float
// transform of the vertex does. The GL multiplies modelView and normalMatrix by the
// vertex in its own order, which can move P and N by a few ulps (a few 1e-7,
// relative); a diffuse term moves by A_d times that, and a specular term by A_s s
// times that, which formulaBound's 1e-6 s per light already covers. So 1e-6 more,
// for the diffuse part; the measured worst case is printed.
double vertexBound(const scenes::Scene& scene, const scenes::Object& object) {
    return formulaBound(scene, object.material) + 1e-6;
}

TEST(RasterFlat, ConstantPerTriangleAndEqualToTheProvokingVertex) {
    const scenes::Scene scene = parse(kVertexLitScene);
    const Frame frame = renderer().render(scene, ShadingMode::flat);
    const Pixels px{frame};
    std::map<std::pair<int, int>, vec3> firstColor;
    double worst = 0.0;
    int trianglesSeen = 0, differFromFirstVertex = 0;
    for (int y = 0; y < frame.height(); ++y) {
        for (int x = 0; x < frame.width(); ++x) {
            if (!px.covered(x, y)) continue;
            const auto key = std::make_pair(px.object(x, y), px.primitive(x, y));
            const vec3 color = px.at(aov::color, x, y);
            auto [it, inserted] = firstColor.emplace(key, color);
            if (!inserted) {
                ASSERT_TRUE(sameBits(it->second.x, color.x) && sameBits(it->second.y, color.y) &&
                            sameBits(it->second.z, color.z))
                    << "flat color varies within triangle " << key.second << " of object " << key.first;
                continue;
            }
            ++trianglesSeen;
            const scenes::Object& object = scene.objects.at(key.first);
            const glm::uvec3 triangle = object.mesh.triangles.at(key.second);
            const Shaded last = vertexValue(scene, object, triangle[2]);  // GL's provoking vertex
            const double error = std::max({maxAbs(color - last.color), maxAbs(px.at(aov::specular, x, y) - last.specular),
                                           maxAbs(px.at(aov::diffuse, x, y) - last.diffuse)});
            worst = std::max(worst, error);
            EXPECT_LE(error, vertexBound(scene, object)) << "triangle " << key.second << " of object " << key.first;
            // The normal layer holds the provoking vertex's unit normal.
            const EyeVertex v = eyeVertex(scene, object, triangle[2]);
            EXPECT_LE(maxAbs(px.at(aov::normal, x, y) - v.normal), 1e-6);
            // Power: the first vertex would have given another color.
            const Shaded first = vertexValue(scene, object, triangle[0]);
            if (maxAbs(first.color - last.color) > 100.0 * vertexBound(scene, object)) ++differFromFirstVertex;
        }
    }
    std::printf("[ measured ] flat: %d triangles, provoking vertex vs C++ at most %.3g\n", trianglesSeen, worst);
    EXPECT_GT(trianglesSeen, 40) << "about half of the sphere's 120 and the floor's top";
    EXPECT_GT(differFromFirstVertex, trianglesSeen / 2) << "the test could not tell the provoking vertex apart";
}

TEST(RasterGouraud, EqualsPerspectiveCorrectInterpolationOfTheVertexValues) {
    const scenes::Scene scene = parse(kVertexLitScene);
    const Frame frame = renderer().render(scene, ShadingMode::gouraud);
    const Pixels px{frame};
    // Interpolation adds llvmpipe's own rounding: its plane equations and 1/w in float
    // give a few ulps of the largest vertex value (measured below 1e-6 of it). The
    // bound: the vertex values' bound plus 2e-6 of the largest vertex value.
    double worst = 0.0, worstLinear = 0.0, worstNormal = 0.0, worstPosition = 0.0;
    std::size_t checked = 0, linearWouldFail = 0;
    for (int y = 0; y < frame.height(); ++y) {
        for (int x = 0; x < frame.width(); ++x) {
            if (!px.covered(x, y)) continue;
            const scenes::Object& object = scene.objects.at(px.object(x, y));
            const glm::uvec3 triangle = object.mesh.triangles.at(px.primitive(x, y));
            const ScreenTriangle t = screenTriangle(scene, object, triangle);
            const glm::dvec3 lambda = screenBarycentrics(t, pixelCentre(frame, x, y));
            const glm::dvec3 b = perspectiveWeights(t, lambda);
            Shaded v[3];
            EyeVertex e[3];
            for (int k = 0; k < 3; ++k) {
                v[k] = vertexValue(scene, object, triangle[k]);
                e[k] = eyeVertex(scene, object, triangle[k]);
            }
            const dvec3 expected = interpolate(b, v[0].color, v[1].color, v[2].color);
            const dvec3 expectedSpecular = interpolate(b, v[0].specular, v[1].specular, v[2].specular);
            const double largest = std::max({maxAbs(v[0].color), maxAbs(v[1].color), maxAbs(v[2].color)});
            const double bound = vertexBound(scene, object) + 2e-6 * largest;
            const double error = std::max(glm::length(dvec3(px.at(aov::color, x, y)) - expected) / std::sqrt(3.0),
                                          maxAbs(vec3(dvec3(px.at(aov::specular, x, y)) - expectedSpecular)));
            worst = std::max(worst, error);
            ASSERT_LE(maxAbs(vec3(dvec3(px.at(aov::color, x, y)) - expected)), bound)
                << "pixel " << x << "," << y << " triangle " << px.primitive(x, y) << " weights " << b.x << " " << b.y << " " << b.z;
            ASSERT_LE(maxAbs(vec3(dvec3(px.at(aov::specular, x, y)) - expectedSpecular)), bound);
            // The N layer: the interpolated normal, renormalized; P: the interpolated
            // eye-space point, which for a flat triangle is the point under the pixel.
            const dvec3 n = glm::normalize(interpolate(b, e[0].rawNormal, e[1].rawNormal, e[2].rawNormal));
            worstNormal = std::max(worstNormal, glm::length(dvec3(px.at(aov::normal, x, y)) - n));
            const dvec3 p = interpolate(b, e[0].position, e[1].position, e[2].position);
            worstPosition = std::max(worstPosition, glm::length(dvec3(px.at(aov::position, x, y)) - p) / glm::length(p));
            // Power: screen-linear weights (no perspective correction) would fail here.
            const dvec3 linear = interpolate(lambda, v[0].color, v[1].color, v[2].color);
            worstLinear = std::max(worstLinear, maxAbs(vec3(dvec3(px.at(aov::color, x, y)) - linear)));
            if (maxAbs(vec3(dvec3(px.at(aov::color, x, y)) - linear)) > bound) ++linearWouldFail;
            ++checked;
        }
    }
    std::printf("[ measured ] gouraud: %zu pixels, color vs interpolated C++ at most %.3g; N %.3g; P %.3g relative; "
                "screen-linear interpolation would be off by up to %.3g (%zu pixels over the bound)\n",
                checked, worst, worstNormal, worstPosition, worstLinear, linearWouldFail);
    EXPECT_GT(checked, frame.pixelCount() / 3);
    EXPECT_LE(worstNormal, 1e-5);
    EXPECT_LE(worstPosition, 1e-5);
    EXPECT_GT(linearWouldFail, checked / 10) << "the scene does not tell perspective-correct interpolation apart";
}

// ---------------------------------------------------------------------------------
// Ids, coverage and the background.

// Three objects that overlap on screen at different depths: a square in front, a
// coarse sphere, a larger tilted square behind; the rest is background.
const char* kIdScene =
    "size 120 90\n"
    "camera 0 0 5  0 0 0  0 1 0  40\n"
    "maxdepth 1\nshadows off\n"
    "directional 0 0 1  1 1 1\n"
    "diffuse 0.5 0.5 0.5\n"
    "vertex -0.6 -0.9 1\nvertex 0.2 -0.9 1\nvertex 0.2 -0.1 1\nvertex -0.6 -0.1 1\n"
    "tri 0 1 2\ntri 0 2 3\n"
    "tessellation 2\n"
    "sphere 0.3 0 0 0.8\n"
    "pushTransform\nrotate 0 1 0 30\n"
    "vertex -1.3 -1 -0.5\nvertex 1.3 -1 -0.5\nvertex 1.3 1.1 -0.5\nvertex -1.3 1.1 -0.5\n"
    "tri 4 5 6\ntri 4 6 7\n"
    "popTransform\n";

TEST(RasterIds, PrimitiveAndObjectIdsNameTheFrontTriangleAtThePixelCentre) {
    const scenes::Scene scene = parse(kIdScene);
    ASSERT_EQ(scene.objects.size(), 3u);
    const Frame frame = renderer().render(scene, ShadingMode::phong);
    const Pixels px{frame};
    std::vector<std::vector<ScreenTriangle>> screen;
    for (const scenes::Object& object : scene.objects) {
        std::vector<ScreenTriangle> triangles;
        for (const glm::uvec3& triangle : object.mesh.triangles) triangles.push_back(screenTriangle(scene, object, triangle));
        screen.push_back(std::move(triangles));
    }
    std::size_t checked = 0, background = 0, ambiguous = 0;
    std::set<int> objectsSeen;
    for (int y = 0; y < frame.height(); ++y) {
        for (int x = 0; x < frame.width(); ++x) {
            // The nearest triangle whose interior holds the pixel centre, in double;
            // pixels within 1e-3 pixel of an edge, or where two depths are within
            // 1e-6, are left out (either answer is right there).
            const glm::dvec2 c = pixelCentre(frame, x, y);
            int bestObject = -1, bestPrimitive = -1;
            double bestDepth = 2.0;
            bool unsure = false;
            for (std::size_t o = 0; o < screen.size(); ++o) {
                for (std::size_t i = 0; i < screen[o].size(); ++i) {
                    const ScreenTriangle& t = screen[o][i];
                    const glm::dvec3 l = screenBarycentrics(t, c);
                    const double longest = std::max({glm::length(t.window[1] - t.window[0]),
                                                     glm::length(t.window[2] - t.window[1]),
                                                     glm::length(t.window[0] - t.window[2])});
                    const double margin = 1e-3 / std::max(longest, 1.0);
                    if (std::min({l.x, l.y, l.z}) < -margin) continue;
                    if (std::min({l.x, l.y, l.z}) < margin) {
                        unsure = true;
                        continue;
                    }
                    const double depth = l.x * t.depth[0] + l.y * t.depth[1] + l.z * t.depth[2];
                    if (std::abs(depth - bestDepth) < 1e-6) unsure = true;
                    if (depth < bestDepth) {
                        bestDepth = depth;
                        bestObject = static_cast<int>(o);
                        bestPrimitive = static_cast<int>(i);
                    }
                }
            }
            if (unsure) {
                ++ambiguous;
                continue;
            }
            if (bestObject < 0) {
                ++background;
                ASSERT_EQ(px.at(aov::coverage, x, y), 0.0f) << "background pixel " << x << "," << y;
                for (const std::string& name : frame.channelNames()) {
                    const bool isId = name == aov::primitiveId || name == aov::objectId;
                    ASSERT_EQ(px.at(name, x, y), isId ? aov::noId : 0.0f) << name << " at background pixel " << x << "," << y;
                }
                continue;
            }
            ++checked;
            objectsSeen.insert(bestObject);
            ASSERT_EQ(px.at(aov::coverage, x, y), 1.0f) << "pixel " << x << "," << y;
            ASSERT_EQ(px.object(x, y), scene.objects[bestObject].id) << "pixel " << x << "," << y;
            ASSERT_EQ(px.primitive(x, y), bestPrimitive) << "pixel " << x << "," << y << " of object " << bestObject;
            // Z is -P.z exactly.
            ASSERT_TRUE(sameBits(px.at(aov::depth, x, y), -px.at(aov::position[2], x, y)));
        }
    }
    std::printf("[ measured ] ids: %zu covered and %zu background pixels checked, %zu on edges left out\n", checked,
                background, ambiguous);
    EXPECT_EQ(objectsSeen.size(), 3u);
    EXPECT_GT(background, frame.pixelCount() / 10);
    EXPECT_LT(ambiguous, frame.pixelCount() / 20);
}

// The benchmark's bare draws (bench/bench_raster.cpp) are only a fair yardstick if they
// draw what the Phong frame draws: the same pixels covered, the same ids where they
// write them, and, for the one that interpolates Phong's inputs, the very eye-space
// position (bit for bit: same vertex expression, same interpolation) and the normal
// Phong normalizes.
TEST(RasterBaselines, CoverTheSamePixelsAndCarryWhatTheyClaim) {
    const scenes::Scene scene = parse(kIdScene);
    const Frame phong = renderer().render(scene, ShadingMode::phong);
    const Pixels ours{phong};
    for (raster::ProgramKind kind : {raster::ProgramKind::baseline, raster::ProgramKind::baselineIds,
                                     raster::ProgramKind::baselinePhongInputs}) {
        SCOPED_TRACE(std::string(raster::toString(kind)));
        Frame bare = aov::makeRenderFrame(scene.width, scene.height);
        renderer().renderBaseline(scene, bare, nullptr, kind);
        const Pixels px{bare};
        const bool ids = kind != raster::ProgramKind::baseline;
        const bool inputs = kind == raster::ProgramKind::baselinePhongInputs;
        std::size_t covered = 0;
        for (int y = 0; y < bare.height(); ++y) {
            for (int x = 0; x < bare.width(); ++x) {
                ASSERT_EQ(px.covered(x, y), ours.covered(x, y)) << "pixel " << x << "," << y;
                if (!ours.covered(x, y)) continue;
                ++covered;
                if (ids) {
                    ASSERT_EQ(px.primitive(x, y), ours.primitive(x, y)) << "pixel " << x << "," << y;
                    ASSERT_EQ(px.object(x, y), ours.object(x, y)) << "pixel " << x << "," << y;
                }
                if (!inputs) continue;
                for (int c = 0; c < 3; ++c) {
                    ASSERT_TRUE(sameBits(px.at(aov::position[c], x, y), ours.at(aov::position[c], x, y)))
                        << aov::position[c] << " at pixel " << x << "," << y;
                }
                ASSERT_TRUE(sameBits(px.at(aov::depth, x, y), ours.at(aov::depth, x, y)));
                // Phong's N is the baseline's N normalized (where it is not zero).
                const vec3 n = px.at(aov::normal, x, y);
                ASSERT_GT(glm::length(n), 0.0f);
                ASSERT_LT(glm::length(glm::normalize(n) - ours.at(aov::normal, x, y)), 1e-6f)
                    << "pixel " << x << "," << y;
            }
        }
        EXPECT_GT(covered, bare.pixelCount() / 5);  // the id scene covers about 27%
    }
    Frame frame = aov::makeRenderFrame(scene.width, scene.height);
    EXPECT_THROW(renderer().renderBaseline(scene, frame, nullptr, raster::ProgramKind::phong), std::invalid_argument);
}

// The frame: the channels of image/aov.h, the metadata, and layers that add up.
TEST(RasterFrame, HasTheAovChannelsAndLayersThatAddUp) {
    const scenes::Scene scene = scenes::parseSceneFile(kSource / "scenes/catalog/analytic/spot-on-quad.scene");
    for (ShadingMode mode : {ShadingMode::flat, ShadingMode::gouraud, ShadingMode::phong}) {
        raster::RasterTimings timings;
        const Frame frame = renderer().render(scene, mode, &timings);
        EXPECT_EQ(frame.channelNames(), aov::makeRenderFrame(1, 1).channelNames());
        EXPECT_EQ(frame.metadata().at(std::string(aov::engineKey)), "raster");
        EXPECT_EQ(frame.metadata().at(std::string(aov::shadingKey)), scenes::toString(mode));
        EXPECT_EQ(frame.metadata().at(std::string(aov::effectsKey)), "attenuation,spot");
        EXPECT_GT(timings.drawMs, 0.0);
        EXPECT_GT(timings.readbackMs, 0.0);
        const Pixels px{frame};
        for (int y = 0; y < frame.height(); ++y) {
            for (int x = 0; x < frame.width(); ++x) {
                if (!px.covered(x, y)) continue;
                // R G B = ((ambient + emission) + diffuse) + specular, bit for bit.
                const vec3 sum = (px.at(aov::ambient, x, y) + px.at(aov::diffuse, x, y)) + px.at(aov::specular, x, y);
                const vec3 color = px.at(aov::color, x, y);
                ASSERT_TRUE(sameBits(sum.x, color.x) && sameBits(sum.y, color.y) && sameBits(sum.z, color.z))
                    << "pixel " << x << "," << y;
                ASSERT_NEAR(glm::length(px.at(aov::normal, x, y)), 1.0f, 1e-6f);
            }
        }
    }
    Frame wrongSize = aov::makeRenderFrame(8, 8);
    EXPECT_THROW(renderer().renderInto(scene, ShadingMode::phong, wrongSize), std::invalid_argument);
}

// ---------------------------------------------------------------------------------
// Determinism: bit-identical across runs, processes and llvmpipe thread counts.

// Every channel of every mode of the lecture scene, as raw bytes.
std::string renderBytes() {
    const scenes::Scene scene = scenes::parseSceneFile(kSource / "scenes/catalog/lecture/mytest3.scene");
    std::string bytes;
    for (ShadingMode mode : {ShadingMode::flat, ShadingMode::gouraud, ShadingMode::phong}) {
        bytes += frameBytes(renderer().render(scene, mode));
    }
    return bytes;
}

// A frame that fits the render targets is drawn in their corner (render_targets.h): it
// has the bits of a frame drawn in targets of its own size, whatever was drawn before.
TEST(RasterDeterminism, AFrameInLargerTargetsHasTheSameBits) {
    scenes::Scene scene = scenes::parseSceneFile(kSource / "scenes/catalog/lecture/mytest3.scene");
    auto at = [&scene](int width, int height) {
        scenes::Scene sized = scene;
        sized.width = width;
        sized.height = height;
        return sized;
    };
    const std::vector<std::pair<int, int>> sizes = {{160, 120}, {97, 61}, {50, 200}, {40, 150}, {160, 120}};
    for (ShadingMode mode : {ShadingMode::flat, ShadingMode::phong}) {
        raster::RasterRenderer reused;
        for (auto [width, height] : sizes) {
            const std::string alone = frameBytes(raster::RasterRenderer().render(at(width, height), mode));
            EXPECT_TRUE(frameBytes(reused.render(at(width, height), mode)) == alone)
                << width << "x" << height << " after the sizes before it, " << scenes::toString(mode);
        }
    }
}

// Run by the test below in a child process, with LP_NUM_THREADS set before the GL
// context exists: writes renderBytes() to $SHADECHECK_RASTER_DUMP.
TEST(RasterDeterminism, DISABLED_WriteRenderForParent) {
    const char* path = std::getenv("SHADECHECK_RASTER_DUMP");
    if (!path) GTEST_SKIP() << "run by RasterDeterminism.BitIdenticalAcrossRunsAndThreadCounts";
    std::ofstream out(path, std::ios::binary);
    out << renderBytes();
    ASSERT_TRUE(out.good());
}

TEST(RasterDeterminism, BitIdenticalAcrossRunsAndThreadCounts) {
    const std::string first = renderBytes();
    ASSERT_FALSE(first.empty());
    EXPECT_TRUE(renderBytes() == first) << "two renders in one process differ";

    const std::filesystem::path self = std::filesystem::read_symlink("/proc/self/exe");
    for (int threads : {1, 2}) {
        const std::filesystem::path dump =
            std::filesystem::temp_directory_path() / ("shadecheck-raster-dump-" + std::to_string(::getpid()) + "-" +
                                                      std::to_string(threads));
        const std::string command = "LP_NUM_THREADS=" + std::to_string(threads) + " SHADECHECK_RASTER_DUMP='" +
                                    dump.string() + "' '" + self.string() +
                                    "' --gtest_also_run_disabled_tests "
                                    "--gtest_filter=RasterDeterminism.DISABLED_WriteRenderForParent > /dev/null";
        const int status = std::system(command.c_str());
        ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << command;
        const std::string child = readFile(dump);
        std::filesystem::remove(dump);
        EXPECT_EQ(child.size(), first.size()) << "LP_NUM_THREADS=" << threads;
        EXPECT_TRUE(child == first) << "LP_NUM_THREADS=" << threads << " gives other bits";
    }
}

// ---------------------------------------------------------------------------------
// The shipped scenes, as PNGs to look at, with checks that a black, unlit or wrongly
// lit image would fail.

struct LayerStats {
    std::size_t covered = 0;
    double meanColor = 0.0;   // mean of (R + G + B) / 3 over covered pixels
    double maxSpecular = 0.0;
};

LayerStats stats(const Frame& frame, int object = -1) {
    const Pixels px{frame};
    LayerStats s;
    for (int y = 0; y < frame.height(); ++y) {
        for (int x = 0; x < frame.width(); ++x) {
            if (!px.covered(x, y) || (object >= 0 && px.object(x, y) != object)) continue;
            ++s.covered;
            const vec3 c = px.at(aov::color, x, y);
            s.meanColor += (c.x + c.y + c.z) / 3.0;
            s.maxSpecular = std::max(s.maxSpecular, maxAbs(px.at(aov::specular, x, y)));
        }
    }
    if (s.covered) s.meanColor /= static_cast<double>(s.covered);
    return s;
}

std::size_t countSpecularAbove(const Frame& frame, double level) {
    const std::span<const float> r = frame.channel(aov::specular[0]);
    return static_cast<std::size_t>(std::count_if(r.begin(), r.end(), [level](float v) { return v > level; }));
}

Frame renderToPng(const scenes::Scene& scene, ShadingMode mode, const std::string& name) {
    const Frame frame = renderer().render(scene, mode);
    const std::filesystem::path path = pngDirectory() / (name + "-" + std::string(scenes::toString(mode)) + ".png");
    shadecheck::image::writePng(frame, path);
    std::printf("[ wrote    ] %s\n", path.c_str());
    return frame;
}

// The lecture demo: the teapot (object 1) on the floor (object 0), lit orange from +x
// and blue from a point light in front of it, below its spout side.
TEST(RasterScenes, LectureTeapotIsLitWithAHighlight) {
    const scenes::Scene scene = scenes::parseSceneFile(kSource / "scenes/catalog/lecture/mytest3.scene");
    for (ShadingMode mode : {ShadingMode::flat, ShadingMode::gouraud, ShadingMode::phong}) {
        const Frame frame = renderToPng(scene, mode, "mytest3");
        const LayerStats floor = stats(frame, 0), teapot = stats(frame, 1);
        EXPECT_GT(floor.covered, frame.pixelCount() / 5) << scenes::toString(mode);
        EXPECT_GT(teapot.covered, frame.pixelCount() / 50) << scenes::toString(mode);
        EXPECT_GT(floor.meanColor, 0.15) << "the floor: ambient 0.2 plus light";
        EXPECT_GT(teapot.meanColor, 0.2);
        EXPECT_GT(teapot.maxSpecular, 0.3) << scenes::toString(mode) << ": the teapot shows a highlight";
        EXPECT_EQ(floor.maxSpecular, 0.0) << "the floor has no specular color";
    }
    // Phong shows the blue point light's pool on the floor in front of the teapot,
    // which the floor's four corner vertices cannot: a floor pixel much bluer than red.
    const Frame phong = renderer().render(scene, ShadingMode::phong);
    const Frame gouraud = renderer().render(scene, ShadingMode::gouraud);
    auto bluest = [](const Frame& frame) {
        const Pixels px{frame};
        double best = 0.0;
        for (int y = 0; y < frame.height(); ++y)
            for (int x = 0; x < frame.width(); ++x)
                if (px.covered(x, y) && px.object(x, y) == 0)
                    best = std::max(best, static_cast<double>(px.at(aov::color[2], x, y) - px.at(aov::color[0], x, y)));
        return best;
    };
    EXPECT_GT(bluest(phong), 0.3);
    EXPECT_LT(bluest(gouraud), bluest(phong) / 2);
}

// The artifact scenes: a coarse sphere whose highlight Phong shows and Gouraud misses
// (missed-highlight), or smears over the triangles around one vertex (highlight-smear).
TEST(RasterScenes, ArtifactScenesShowWhatTheyAreFor) {
    const scenes::Scene missed = scenes::parseSceneFile(kSource / "scenes/catalog/artifacts/missed-highlight.scene");
    const Frame missedPhong = renderToPng(missed, ShadingMode::phong, "missed-highlight");
    const Frame missedGouraud = renderToPng(missed, ShadingMode::gouraud, "missed-highlight");
    EXPECT_GT(stats(missedPhong).maxSpecular, 0.5) << "Phong shows the highlight";
    EXPECT_LT(stats(missedGouraud).maxSpecular, 1e-3) << "Gouraud misses it (every vertex is outside the lobe)";
    EXPECT_GT(stats(missedGouraud).meanColor, 0.05) << "but the sphere is lit";

    const scenes::Scene smear = scenes::parseSceneFile(kSource / "scenes/catalog/artifacts/highlight-smear.scene");
    const Frame smearPhong = renderToPng(smear, ShadingMode::phong, "highlight-smear");
    const Frame smearGouraud = renderToPng(smear, ShadingMode::gouraud, "highlight-smear");
    EXPECT_GT(stats(smearPhong).maxSpecular, 0.9) << "the peak sits where N = H";
    const std::size_t phongSpot = countSpecularAbove(smearPhong, 0.1);
    const std::size_t gouraudSpot = countSpecularAbove(smearGouraud, 0.1);
    EXPECT_GT(phongSpot, 20u);
    EXPECT_GT(gouraudSpot, 4 * phongSpot) << "Gouraud spreads the vertex's highlight over its triangles";
}

// hw2's demo scene (from ../shared/conformance, when present): a teapot on a floor with
// four pillars, each with a sphere on top, under a directional and a point light.
TEST(RasterConformance, Hw2DemoRendersEveryObjectLit) {
    const std::filesystem::path path = kSource / "../shared/conformance/cse167/hw2-demo.txt";
    if (!std::filesystem::exists(path)) GTEST_SKIP() << path << " is absent";
    const scenes::Scene scene = scenes::parseSceneFile(path);
    ASSERT_EQ(scene.dialect, scenes::Dialect::hw2);
    const Frame frame = renderToPng(scene, scene.shading, "hw2-demo");
    ASSERT_GE(scene.objects.size(), 10u) << "teapot, floor, four pillars, four spheres";
    for (const scenes::Object& object : scene.objects) {
        const LayerStats s = stats(frame, object.id);
        EXPECT_GT(s.covered, 30u) << "object " << object.id << " (" << scenes::toString(object.kind) << ") is visible";
        EXPECT_GT(s.meanColor, 0.05) << "object " << object.id << " is lit";
    }
    EXPECT_GT(stats(frame, scene.objects[0].id).maxSpecular, 0.3) << "the teapot (shininess 100) has a highlight";
}

}  // namespace
