// One packet of 16 primary rays followed through shadows and mirror bounces.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "raytrace/aov_strip.h"
#include "raytrace/camera_rays.h"
#include "raytrace/eye_scene.h"
#include "raytrace/lights.h"
#include "raytrace/shade.h"
#include "raytrace/surface.h"
#include "raytrace/tracer.h"
#include "raytrace/vertex_shades.h"

namespace shadecheck::raytrace {

// What the trace simulates, decided once per frame.
struct TraceSettings {
    TraceShading mode = TraceShading::phong;
    bool shadows = false;
    bool reflection = false;
    int maxDepth = 1;  // ray segments per path: 1 = the primary ray only
};

struct RayCounts {
    std::uint64_t primary = 0;
    std::uint64_t shadow = 0;
    std::uint64_t reflection = 0;
};

// Traces packets with rtcIntersect16 / rtcOccluded16. Holds scratch space, so one
// instance per thread; the results of a lane depend on that lane's ray alone, never
// on which lanes share its packet or which thread runs it.
class BlockTracer {
public:
    static constexpr int lanes = packetLanes;  // raytrace/shade.h: a packet is shaded at once
    static_assert(lanes == PacketSamples::lanes);

    // vertexShades: the frame's shared vertex light for gouraud and flat primary hits;
    // null: each hit shades its triangle's vertices itself (the plain path).
    BlockTracer(const EyeScene& scene, const std::vector<TraceLight>& lights, const TraceSettings& settings,
                VertexShades* vertexShades = nullptr);

    // A packet of primary rays, cast, whose hits wait to be shaded.
    struct PrimaryHits {
        alignas(64) RTCRayHit16 packet;
        alignas(64) int valid[lanes];
    };

    // Casts primary rays from the eye (z = -1, so t is depth) for the active lanes,
    // limited to [tnear, tfar] as GL clips, and starts fetching the surface data that
    // shading the hits will read (prefetchSurfaces): cast the next packet before
    // finishing this one, and the fetch overlaps that cast instead of stalling.
    void castPrimary(const PrimaryRays& rays, float tnear, float tfar, PrimaryHits& hits, RayCounts& counts) const;

    // Shades the hits (casting their shadow and mirror rays) and fills every lane of
    // out: what each active lane's ray found (every AOV layer), background elsewhere.
    void finish(PrimaryHits& hits, PacketSamples& out, RayCounts& counts);

private:
    // One binary shadow ray per light for each hit lane; fills visibility.
    void castShadows(const SurfacePacket& points, RayCounts& counts);

    const EyeScene& scene;
    const std::vector<TraceLight>& lights;
    TraceSettings settings;
    // level(d, i): the direct light at the d-th surface along lane i's path and that
    // surface's mirror weight (its specular color).
    struct Level {
        glm::vec3 color;
        glm::vec3 reflectance;
    };
    SurfacePacket surfaces;                   // this level's hits
    ShadePacket shades;                       // and their shades
    std::vector<Level> levels;                // maxDepth * lanes
    std::vector<std::uint8_t> visibility;     // lanes * lights, 1 = lit
    VertexShades* vertexShades;
    VertexShades::Scratch vertexScratch;
};

}  // namespace shadecheck::raytrace
