// raytrace::surfacePacket, a packet's hits as surface points: a packet on one mesh
// (read without a branch per lane) gives each lane the same point as a packet whose
// lanes hit different objects (read lane by lane), and that point is the interpolation
// the tracer documents; lanes without a hit hold the harmless point.
#include <gtest/gtest.h>

#include <array>
#include <bit>
#include <cstdint>
#include <random>

#include <glm/glm.hpp>

#include "raytrace/embree_device.h"
#include "raytrace/eye_scene.h"
#include "raytrace/surface.h"
#include "scenes/parser.h"
#include "support/same_bits.h"

namespace {

using shadecheck::test_support::sameBits;

using namespace shadecheck;
using raytrace::packetLanes;

// Two tessellated spheres, the second squashed (its normals are not unit length after
// the inverse transpose, which the interpolation must keep).
scenes::Scene twoSpheres() {
    return scenes::parseSceneText(R"(
size 64 64
camera 0 0 6  0 0 0  0 1 0  40
tessellation 6
ambient 0.1 0.1 0.1
sphere -1 0 0 0.8
pushTransform
scale 1.8 1 0.5
sphere 0.6 0 0 0.5
popTransform
)", "two-spheres.scene", ".");
}

// Random hits on object 0 in every lane but the misses; Embree's fields as it fills them.
RTCRayHit16 randomHits(std::mt19937& rng, const raytrace::EyeObject& object, int* valid) {
    std::uniform_real_distribution<float> unit(0.0f, 1.0f);
    std::uniform_int_distribution<unsigned> triangle(0, static_cast<unsigned>(object.triangles.size() - 1));
    RTCRayHit16 packet{};
    for (int i = 0; i < packetLanes; ++i) {
        valid[i] = -1;
        packet.ray.dir_x[i] = unit(rng) - 0.5f;
        packet.ray.dir_y[i] = unit(rng) - 0.5f;
        packet.ray.dir_z[i] = -1.0f;
        packet.ray.tfar[i] = 3.0f + unit(rng);
        float u = unit(rng), v = unit(rng);
        if (u + v > 1.0f) u = 1.0f - u, v = 1.0f - v;
        packet.hit.u[i] = u;
        packet.hit.v[i] = v;
        packet.hit.Ng_x[i] = unit(rng) - 0.5f;
        packet.hit.Ng_y[i] = unit(rng) - 0.5f;
        packet.hit.Ng_z[i] = unit(rng);
        packet.hit.primID[i] = triangle(rng);
        packet.hit.geomID[i] = unit(rng) < 0.2f ? RTC_INVALID_GEOMETRY_ID : 0u;
    }
    return packet;
}

TEST(SurfacePacket, OneMeshAndMixedObjectsGiveTheSamePoints) {
    const scenes::Scene scene = twoSpheres();
    const raytrace::EmbreeDevice device;
    const raytrace::EyeScene eye(device, scene, false);
    ASSERT_EQ(eye.objectCount(), 2u);
    const raytrace::EyeObject& mesh = eye.object(0);
    std::mt19937 rng(20261220u);
    for (int round = 0; round < 200; ++round) {
        int valid[packetLanes];
        RTCRayHit16 one = randomHits(rng, mesh, valid);
        one.hit.geomID[0] = 0;  // at least one hit
        RTCRayHit16 mixed = one;
        mixed.hit.geomID[packetLanes - 1] = 1;  // the last lane on the other sphere
        mixed.hit.primID[packetLanes - 1] = 0;
        raytrace::SurfacePacket a, b;
        raytrace::surfacePacket(eye, one, valid, raytrace::TraceShading::phong, a);
        raytrace::surfacePacket(eye, mixed, valid, raytrace::TraceShading::phong, b);
        ASSERT_EQ(a.sole, &mesh);
        ASSERT_EQ(b.sole, nullptr);
        for (int i = 0; i + 1 < packetLanes; ++i) {
            ASSERT_EQ(a.hit.on[i] != 0, one.hit.geomID[i] == 0u) << "lane " << i;
            ASSERT_EQ(a.hit.on[i], b.hit.on[i]);
            EXPECT_TRUE(sameBits(a.position.at(i), b.position.at(i))) << "lane " << i;
            EXPECT_TRUE(sameBits(a.normal.at(i), b.normal.at(i))) << "lane " << i;
            EXPECT_TRUE(sameBits(a.geometricNormal.at(i), b.geometricNormal.at(i))) << "lane " << i;
            if (a.hit.on[i] == 0) {  // the harmless point: facing the eye from z = -1
                EXPECT_EQ(a.object[i], nullptr);
                EXPECT_EQ(a.position.at(i), glm::vec3(0.0f, 0.0f, -1.0f));
                EXPECT_EQ(a.normal.at(i), glm::vec3(0.0f, 0.0f, 1.0f));
                continue;
            }
            // The documented normal: the corners' transformed normals interpolated with
            // Embree's barycentrics, renormalized.
            const std::array<glm::vec3, 3>& n = mesh.cornerNormals[one.hit.primID[i]];
            const float u = one.hit.u[i], v = one.hit.v[i];
            EXPECT_TRUE(sameBits(a.normal.at(i), glm::normalize((1.0f - u - v) * n[0] + u * n[1] + v * n[2])))
                << "lane " << i;
            EXPECT_EQ(a.position.at(i), one.ray.tfar[i] * glm::vec3(one.ray.dir_x[i], one.ray.dir_y[i], -1.0f));
            EXPECT_EQ(a.object[i], &mesh);
        }
        if (HasFailure()) return;
    }
}

}  // namespace
