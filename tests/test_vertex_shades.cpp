// raytrace::VertexShades, the gouraud and flat hits' vertex light shaded once a frame,
// against the plain path (raytrace::shade of each lane, its triangle's vertices shaded
// for it): the same bits, hit by hit and frame by frame, on every catalog scene and on
// scenes with every light kind, shadows and mirror reflection, for 1 and 2 threads and
// frame after frame.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include <tbb/task_arena.h>

#include "image/aov.h"
#include "image/png_io.h"
#include "raytrace/block_tracer.h"
#include "raytrace/camera_rays.h"
#include "raytrace/embree_device.h"
#include "raytrace/eye_scene.h"
#include "raytrace/fp_mode.h"
#include "raytrace/frame_loop.h"
#include "raytrace/lights.h"
#include "raytrace/shade.h"
#include "raytrace/vertex_shades.h"
#include "scenes/parser.h"
#include "support/same_bits.h"

namespace {

using namespace shadecheck;
using raytrace::TraceShading;
using shadecheck::test_support::sameBits;

const std::filesystem::path catalog = std::filesystem::path(SHADECHECK_SOURCE_DIR) / "scenes" / "catalog";

// Every light kind the tracer has: directional, point and spot, attenuated (the scene
// has attenuation, so every point and spot light is), with shadows, mirror reflection
// off the floor and the spheres, and three objects.
const char* everyLightKind = R"(
size 120 90
camera 0 -4 3  0 0 0.3  0 0 1  45
maxdepth 3
shadows on
tessellation 5
directional -0.3 -0.5 1  0.3 0.3 0.4
point 1 -1 3  0.8 0.8 0.8
attenuation 1 0.2 0.1
point -1.5 1 1.5  0.6 0.4 0.2
spot 0 -2 3  0 0.5 -1  35 8  0.9 0.9 0.7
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
shininess 80
pushTransform
translate -0.6 0 0.5
scale 0.5 0.3 0.5
sphere 0 0 0 1
popTransform
diffuse 0.2 0.6 0.2
specular 0 0 0
sphere 0.7 0.3 0.45 0.45
)";

// The same without attenuation: the unattenuated point and spot kinds.
std::string withoutAttenuation() {
    std::string text = everyLightKind;
    text.replace(text.find("attenuation 1 0.2 0.1\n"), std::string("attenuation 1 0.2 0.1\n").size(), "");
    return text;
}

// The tracer's parts for a scene, as Tracer puts them together (raytrace/tracer.cpp).
struct TracedScene {
    explicit TracedScene(scenes::Scene parsed)
        : scene(std::move(parsed)), simulated(scene.effects),
          camera(scene.camera, scene.width, scene.height), lights(raytrace::prepareLights(scene.lights, simulated)),
          bvh([&] {
              raytrace::ScopedFlushDenormals flush;
              return std::make_unique<raytrace::EyeScene>(device, scene, false);
          }()) {}

    raytrace::TraceSettings settings(TraceShading mode) const {
        return {mode, simulated.shadows, simulated.reflection, simulated.reflection ? scene.maxDepth : 1};
    }

    image::Frame render(TraceShading mode, int threads, raytrace::VertexShades* shared) const {
        image::Frame frame = image::aov::makeRenderFrame(scene.width, scene.height);
        tbb::task_arena arena(threads);
        raytrace::renderFrame(*bvh, camera, lights, settings(mode), arena, frame, shared);
        return frame;
    }

    scenes::Scene scene;
    scenes::Effects simulated;
    raytrace::EmbreeDevice device;
    raytrace::CameraRays camera;
    std::vector<raytrace::TraceLight> lights;
    std::unique_ptr<raytrace::EyeScene> bvh;
};

void expectIdentical(const image::Frame& a, const image::Frame& b) {
    ASSERT_EQ(a.channelNames(), b.channelNames());
    for (const std::string& name : a.channelNames()) {
        auto x = a.channel(name), y = b.channel(name);
        ASSERT_EQ(std::memcmp(x.data(), y.data(), x.size_bytes()), 0) << "channel " << name << " differs";
    }
}

std::size_t coveredPixels(const image::Frame& f) {
    std::size_t n = 0;
    for (float a : f.channel(image::aov::coverage)) n += a > 0.0f;
    return n;
}

// The shared vertex shades give the plain path's frame, bit for bit, on frames traced
// with each of `threadCounts` in turn (a repeated count: the next frame, which shades
// its vertices anew).
void expectSharedEqualsPlain(const TracedScene& s, std::vector<int> threadCounts,
                             std::size_t perLightLimit = raytrace::VertexShades::perLightLimitBytes) {
    for (TraceShading mode : {TraceShading::gouraud, TraceShading::flat}) {
        SCOPED_TRACE(std::string(raytrace::toString(mode)));
        const image::Frame plain = s.render(mode, 1, nullptr);
        raytrace::VertexShades shared(*s.bvh, s.lights, s.simulated.shadows, perLightLimit);
        for (int threads : threadCounts) {
            SCOPED_TRACE("threads " + std::to_string(threads));
            expectIdentical(s.render(mode, threads, &shared), plain);
            if (coveredPixels(plain) > 0) {
                EXPECT_GT(shared.verticesShadedThisFrame(), 0u);
            }
        }
    }
}

TEST(VertexShades, EveryCatalogSceneGivesThePlainPathsFrame) {
    int scenesTried = 0;
    for (const auto& entry : std::filesystem::recursive_directory_iterator(catalog)) {
        if (entry.path().extension() != ".scene" || entry.path().parent_path().filename() == "exceptions") continue;
        SCOPED_TRACE(entry.path().string());
        const TracedScene s(scenes::parseSceneFile(entry.path()));
        expectSharedEqualsPlain(s, {1, 2});
        ++scenesTried;
        if (HasFailure()) return;
    }
    EXPECT_GT(scenesTried, 30);
}

TEST(VertexShades, EveryLightKindShadowsAndMirrorsGiveThePlainPathsFrame) {
    for (const std::string& text : {std::string(everyLightKind), withoutAttenuation()}) {
        const TracedScene s(scenes::parseSceneText(text, "lights.scene", "."));
        ASSERT_TRUE(s.simulated.shadows && s.simulated.reflection && s.simulated.spotLights);
        using Kind = raytrace::TraceLight::Kind;
        const bool attenuated = s.simulated.attenuation;
        SCOPED_TRACE(attenuated ? "attenuated" : "unattenuated");
        ASSERT_EQ(s.lights.size(), 4u);  // in the sum's order: directional, point, spot
        EXPECT_EQ(s.lights[0].kind, Kind::directional);
        EXPECT_EQ(s.lights[1].kind, attenuated ? Kind::attenuatedPoint : Kind::point);
        EXPECT_EQ(s.lights[3].kind, attenuated ? Kind::attenuatedSpot : Kind::spot);
        const image::Frame plain = s.render(TraceShading::gouraud, 1, nullptr);
        ASSERT_GT(coveredPixels(plain), 5000u);
        // Each light's terms kept apart (the default), and the sum only, where a hit
        // that some light misses takes the plain path.
        expectSharedEqualsPlain(s, {1, 2, 2, 1});
        expectSharedEqualsPlain(s, {1, 2, 2, 1}, 0);
    }
}

// No light at all, shadows on: no terms to keep per light, the ambient and emission only.
TEST(VertexShades, NoLightGivesThePlainPathsFrame) {
    const TracedScene s(scenes::parseSceneText(
        "size 64 48\ncamera 0 0 4  0 0 0  0 1 0  40\nshadows on\nmaxdepth 1\nambient 0.2 0.1 0.1\n"
        "emission 0.05 0.05 0\nsphere 0 0 0 1\n",
        "dark.scene", "."));
    ASSERT_TRUE(s.lights.empty() && s.simulated.shadows);
    expectSharedEqualsPlain(s, {1, 2});
}

// Packet by packet: hits on every triangle of the scene at random barycentrics, a
// quarter of the lanes without a hit, random visibility, in both layouts, each packet
// over several objects and over one (SurfacePacket::sole), against shade() of each hit.
TEST(VertexShades, EachHitEqualsTheScalarShade) {
    const TracedScene s(scenes::parseSceneText(everyLightKind, "lights.scene", "."));
    std::vector<raytrace::SurfacePoint> points;
    std::mt19937 rng(20261220u);
    std::uniform_real_distribution<float> unit(0.0f, 1.0f);
    for (std::size_t o = 0; o < s.bvh->objectCount(); ++o) {
        const raytrace::EyeObject& object = s.bvh->object(static_cast<unsigned>(o));
        for (unsigned t = 0; t < object.triangles.size(); ++t) {
            raytrace::SurfacePoint point;
            point.object = &object;
            point.primID = t;
            point.u = unit(rng) * 0.5f;
            point.v = unit(rng) * 0.5f;
            points.push_back(point);
        }
    }
    const std::size_t lightCount = s.lights.size();
    for (std::size_t limit : {raytrace::VertexShades::perLightLimitBytes, std::size_t{0}}) {
        SCOPED_TRACE(limit == 0 ? "the sum over all lights only" : "each light's terms");
        raytrace::VertexShades shared(*s.bvh, s.lights, true, limit);
        raytrace::VertexShades::Scratch scratch = shared.makeScratch();
        int sharedHits = 0, plainHits = 0;
        for (int frame = 0; frame < 2; ++frame) {
            shared.beginFrame();
            for (bool oneObject : {false, true}) {
                std::shuffle(points.begin(), points.end(), rng);
                if (oneObject) {
                    std::stable_partition(points.begin(), points.end(),
                                          [&](const auto& p) { return p.object == &s.bvh->object(0); });
                }
                for (std::size_t first = 0; first + raytrace::packetLanes <= points.size();
                     first += raytrace::packetLanes) {
                    raytrace::SurfacePacket packet;
                    const raytrace::EyeObject* sole = points[first].object;
                    for (int i = 0; i < raytrace::packetLanes; ++i) {
                        const raytrace::SurfacePoint& p = points[first + static_cast<std::size_t>(i)];
                        sole = p.object == sole ? sole : nullptr;
                        if (unit(rng) < 0.75f) {
                            packet.set(i, p);
                        } else {
                            packet.setMiss(i);
                        }
                    }
                    packet.sole = oneObject ? sole : nullptr;
                    if (oneObject && !sole) continue;  // past the first object's triangles
                    std::vector<std::uint8_t> visibility(raytrace::packetLanes * lightCount);
                    for (std::uint8_t& v : visibility) v = unit(rng) < 0.8f ? 1 : 0;
                    for (TraceShading mode : {TraceShading::gouraud, TraceShading::flat}) {
                        raytrace::ShadePacket shades;
                        raytrace::LaneMask shaded;
                        shared.shadePacket(packet, mode, visibility.data(), scratch, shades, shaded);
                        for (int i = 0; i < raytrace::packetLanes; ++i) {
                            if (packet.hit.on[i] == 0) {
                                EXPECT_EQ(shaded.on[i], 0);
                                continue;
                            }
                            if (shaded.on[i] == 0) {
                                ++plainHits;
                                continue;
                            }
                            ++sharedHits;
                            const raytrace::Shade expected =
                                raytrace::shade(packet.at(i), s.lights, visibility.data() + i * lightCount, mode);
                            ASSERT_TRUE(sameBits(shades.color.at(i), expected.color)) << "lane " << i;
                            ASSERT_TRUE(sameBits(shades.ambient.at(i), expected.ambient)) << "lane " << i;
                            ASSERT_TRUE(sameBits(shades.diffuse.at(i), expected.diffuse)) << "lane " << i;
                            ASSERT_TRUE(sameBits(shades.specular.at(i), expected.specular)) << "lane " << i;
                        }
                    }
                }
            }
        }
        EXPECT_GT(sharedHits, 500);
        // The sum-only layout leaves a hit that some light misses to the plain path.
        if (limit == 0) {
            EXPECT_GT(plainHits, 500);
        } else {
            EXPECT_EQ(plainHits, 0);
        }
    }
}

// Gouraud and flat as the tracer renders them, to look at: $TMPDIR/shadecheck-vertex-shades.
TEST(VertexShades, WritePngsToLookAt) {
    const std::filesystem::path out = std::filesystem::temp_directory_path() / "shadecheck-vertex-shades";
    std::filesystem::create_directories(out);
    const TracedScene s(scenes::parseSceneText(everyLightKind, "lights.scene", "."));
    raytrace::VertexShades shared(*s.bvh, s.lights, s.simulated.shadows);
    for (TraceShading mode : {TraceShading::gouraud, TraceShading::flat}) {
        image::writePng(s.render(mode, 2, &shared), out / (std::string(raytrace::toString(mode)) + ".png"));
    }
}

}  // namespace
