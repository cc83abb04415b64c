// raytrace::shadePacketAtHits, the vectorized shading of a packet, against the scalar
// raytrace::shade of each lane: the same bits, for every light kind, with and without
// shadows, on random points and on the formula's edge cases (light at the surface
// point, L = -E, far lights, c0 = 0 attenuation, shininess 0 and huge, spot cutoffs).
#include <gtest/gtest.h>

#include <bit>
#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "raytrace/lights.h"
#include "raytrace/shade.h"
#include "raytrace/surface.h"
#include "support/same_bits.h"

namespace {

using shadecheck::test_support::sameBits;

using namespace shadecheck;
using raytrace::packetLanes;
using raytrace::TraceLight;

std::string show(glm::vec3 v) {
    return "(" + std::to_string(v.x) + ", " + std::to_string(v.y) + ", " + std::to_string(v.z) + ")";
}

glm::vec3 unitVector(std::mt19937& rng) {
    std::normal_distribution<float> normal;
    glm::vec3 v(normal(rng), normal(rng), normal(rng));
    return glm::length(v) > 1e-3f ? glm::normalize(v) : glm::vec3(0.0f, 0.0f, 1.0f);
}

std::vector<TraceLight> lightsOfEveryKind() {
    std::vector<TraceLight> lights(7);
    lights[0].kind = TraceLight::Kind::directional;
    lights[0].direction = glm::normalize(glm::vec3(0.3f, 0.5f, 0.8f));
    lights[0].color = glm::vec3(0.8f, 0.7f, 0.6f);
    lights[1].kind = TraceLight::Kind::point;
    lights[1].position = glm::vec3(-1.0f, 2.0f, 1.0f);
    lights[1].color = glm::vec3(0.5f, 0.5f, 0.9f);
    lights[2].kind = TraceLight::Kind::attenuatedPoint;
    lights[2].position = glm::vec3(0.5f, -0.5f, -2.0f);
    lights[2].color = glm::vec3(1.0f, 0.2f, 0.3f);
    lights[2].attenuation = glm::vec3(0.0f, 0.3f, 0.7f);  // c0 = 0: 1/d grows without bound near it
    lights[3].kind = TraceLight::Kind::attenuatedSpot;
    lights[3].position = glm::vec3(0.0f, 3.0f, -3.0f);
    lights[3].direction = glm::normalize(glm::vec3(0.0f, -1.0f, 0.0f));
    lights[3].color = glm::vec3(0.9f);
    lights[3].attenuation = glm::vec3(1.0f, 0.1f, 0.01f);
    lights[3].cosCutoff = 0.8f;
    lights[3].spotExponent = 12.0f;
    lights[4].kind = TraceLight::Kind::point;  // very far: its offset is rescaled
    lights[4].position = glm::vec3(3e20f, -2e20f, 1e20f);
    lights[4].color = glm::vec3(0.3f);
    lights[5].kind = TraceLight::Kind::directional;  // towards -z: L = -E for a viewer at +z
    lights[5].direction = glm::vec3(0.0f, 0.0f, -1.0f);
    lights[5].color = glm::vec3(0.4f);
    lights[6].kind = TraceLight::Kind::spot;  // without attenuation
    lights[6].position = glm::vec3(1.0f, 1.0f, 1.0f);
    lights[6].direction = glm::normalize(glm::vec3(-0.3f, -0.3f, -1.0f));
    lights[6].color = glm::vec3(0.7f, 0.6f, 0.5f);
    lights[6].cosCutoff = 0.5f;
    lights[6].spotExponent = 3.0f;
    return lights;
}

struct Case {
    std::vector<raytrace::EyeObject> objects;  // one material per lane
    std::vector<raytrace::SurfacePoint> points;
    raytrace::SurfacePacket packet;  // points at the lanes with a hit
};

// Random points on a random packet, a quarter of the lanes without a hit; some lanes
// put on the formula's edges.
Case randomCase(std::mt19937& rng, const std::vector<TraceLight>& lights) {
    std::uniform_real_distribution<float> unit(0.0f, 1.0f);
    Case c;
    c.objects.resize(packetLanes);
    c.points.resize(packetLanes);
    for (int i = 0; i < packetLanes; ++i) {
        scenes::Material& m = c.objects[static_cast<std::size_t>(i)].material;
        m.ambient = glm::vec3(unit(rng), unit(rng), unit(rng)) * 0.2f;
        m.emission = unit(rng) < 0.2f ? glm::vec3(unit(rng)) : glm::vec3(0.0f);
        m.diffuse = glm::vec3(unit(rng), unit(rng), unit(rng));
        m.specular = glm::vec3(unit(rng), unit(rng), unit(rng));
        const float pick = unit(rng);
        m.shininess = pick < 0.1f ? 0.0f : (pick < 0.2f ? 1e9f : std::exp(unit(rng) * std::log(1000.0f)));

        raytrace::SurfacePoint& p = c.points[static_cast<std::size_t>(i)];
        p.object = &c.objects[static_cast<std::size_t>(i)];
        p.position = glm::vec3(unit(rng) * 4.0f - 2.0f, unit(rng) * 4.0f - 2.0f, -1.0f - unit(rng) * 5.0f);
        p.viewer = unit(rng) < 0.8f ? glm::vec3(0.0f) : unitVector(rng);  // a mirror bounce's origin
        p.normal = unitVector(rng);
        const float edge = unit(rng);
        if (edge < 0.08f) p.position = lights[1].position;                                // light at the point
        else if (edge < 0.16f) p.position = lights[2].position + 1e-3f * unitVector(rng);  // 1/d huge
        else if (edge < 0.24f) p.viewer = p.position + glm::vec3(0.0f, 0.0f, 1.0f);        // E = -L of light 5
        else if (edge < 0.32f) p.normal = -p.normal;
        if (unit(rng) < 0.75f) {
            c.packet.set(i, p);
        } else {
            c.packet.setMiss(i);
        }
    }
    return c;
}

void expectPacketEqualsScalar(const Case& c, const std::vector<TraceLight>& lights, const std::uint8_t* visibility,
                              raytrace::TraceShading mode) {
    raytrace::ShadePacket shades;
    raytrace::shadePacketAtHits(c.packet, lights, visibility, shades);
    for (int i = 0; i < packetLanes; ++i) {
        if (c.packet.hit.on[i] == 0) continue;  // the packet holds no point to compare there
        const std::uint8_t* visible = visibility ? visibility + static_cast<std::size_t>(i) * lights.size() : nullptr;
        const raytrace::Shade scalar = raytrace::shade(c.points[static_cast<std::size_t>(i)], lights, visible, mode);
        const raytrace::Shade lane{shades.color.at(i), shades.ambient.at(i), shades.diffuse.at(i),
                                   shades.specular.at(i)};
        EXPECT_TRUE(sameBits(lane.color, scalar.color)) << "lane " << i << ": color " << show(lane.color)
                                                              << " vs " << show(scalar.color);
        EXPECT_TRUE(sameBits(lane.ambient, scalar.ambient)) << "lane " << i;
        EXPECT_TRUE(sameBits(lane.diffuse, scalar.diffuse)) << "lane " << i << ": diffuse "
                                                                  << show(lane.diffuse) << " vs "
                                                                  << show(scalar.diffuse);
        EXPECT_TRUE(sameBits(lane.specular, scalar.specular)) << "lane " << i << ": specular "
                                                                    << show(lane.specular) << " vs "
                                                                    << show(scalar.specular);
    }
}

TEST(PacketShading, EqualsTheScalarShadingBitForBit) {
    const std::vector<TraceLight> lights = lightsOfEveryKind();
    std::mt19937 rng(20261214u);
    std::uniform_real_distribution<float> unit(0.0f, 1.0f);
    for (int packet = 0; packet < 4000; ++packet) {
        const Case c = randomCase(rng, lights);
        for (raytrace::TraceShading mode : {raytrace::TraceShading::phong, raytrace::TraceShading::exact}) {
            expectPacketEqualsScalar(c, lights, nullptr, mode);
        }
        // Shadows: a random subset of the lights reaches each lane.
        std::vector<std::uint8_t> visibility(static_cast<std::size_t>(packetLanes) * lights.size());
        for (std::uint8_t& v : visibility) v = unit(rng) < 0.6f ? 1 : 0;
        expectPacketEqualsScalar(c, lights, visibility.data(), raytrace::TraceShading::phong);
        if (HasFailure()) return;  // one packet's report is enough
    }
}

// A packet whose hits all share one object (the usual case) reads that object's
// material once for every lane: the same bits as the scalar shading, and as the packet
// that reads each lane's own.
TEST(PacketShading, OneObjectUnderThePacketEqualsTheScalarShading) {
    const std::vector<TraceLight> lights = lightsOfEveryKind();
    std::mt19937 rng(20261220u);
    for (int packet = 0; packet < 500; ++packet) {
        Case c = randomCase(rng, lights);
        for (int i = 0; i < packetLanes; ++i) {
            c.points[static_cast<std::size_t>(i)].object = &c.objects[0];
            if (c.packet.hit.on[i] != 0) c.packet.object[i] = &c.objects[0];
        }
        c.packet.sole = &c.objects[0];
        expectPacketEqualsScalar(c, lights, nullptr, raytrace::TraceShading::phong);
        if (HasFailure()) return;
    }
}

// Which points the packet path takes: those shaded at the hit itself.
TEST(PacketShading, TakesThePointsShadedAtTheHit) {
    raytrace::EyeObject mesh;
    EXPECT_TRUE(raytrace::shadesAtHit(mesh, raytrace::TraceShading::phong));
    EXPECT_TRUE(raytrace::shadesAtHit(mesh, raytrace::TraceShading::exact));
    EXPECT_FALSE(raytrace::shadesAtHit(mesh, raytrace::TraceShading::gouraud));
    EXPECT_FALSE(raytrace::shadesAtHit(mesh, raytrace::TraceShading::flat));
}

}  // namespace
