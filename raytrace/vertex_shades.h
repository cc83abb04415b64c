// The light at each mesh vertex, shaded once per frame and shared by the gouraud and
// flat primary hits whose triangles touch it.
#pragma once

#include <cstddef>
#include <cstdint>
#include <type_traits>
#include <vector>

#include <embree3/rtcore.h>

#include "image/plane_allocator.h"
#include "raytrace/eye_scene.h"
#include "raytrace/lights.h"
#include "raytrace/shade.h"
#include "raytrace/surface.h"

namespace shadecheck::raytrace {

// The plain path, shade() of each lane, computes the formula at its triangle's three
// vertices (flat: one), so a vertex is shaded once for every pixel around it. Here each
// vertex a frame's primary hits touch is shaded once (shadeVertex) and kept for the
// frame; a hit then adds up its lights and interpolates (shadePacketFromVertices), the
// same operations on the same values as shade() makes, so the same bits.
// Only primary hits: they see the eye at the origin, the viewer a vertex's E assumes
// here; a mirror hit's viewer is its own, and it takes the plain path.
//
// Shadows: visibility belongs to the hit, the vertex's light does not. When shadows are
// simulated, each vertex keeps every light's terms apart, and a hit adds those of the
// lights that reach it, in light order (sumVisible): shade()'s sum, term for term. Where
// that would take more than perLightLimitBytes, a vertex keeps the sum over all lights
// only, and a hit that some light does not reach takes the plain path.
//
// Threads share it without locks: a vertex's stamp says whether its light is this
// frame's. A thread that finds it not yet published shades the vertex itself; the first
// to claim the stamp stores what it shaded and publishes it (release). Whoever shades a
// vertex gets the same bits, so the frame does not depend on which thread did.
class VertexShades {
public:
    static constexpr std::size_t perLightLimitBytes = std::size_t{256} << 20;

    // perLightLimit: the most bytes that keeping each light's terms apart may take
    // (tests lower it to try the sum-only layout).
    VertexShades(const EyeScene& scene, const std::vector<TraceLight>& lights, bool shadows,
                 std::size_t perLightLimit = perLightLimitBytes);

    // The memory held for meshes of `vertices` vertices in all (tracerBytes counts it).
    static std::size_t bytes(std::size_t vertices, std::size_t lights, bool shadows);

    // Before each frame, from one thread: every vertex is due to be shaded again.
    void beginFrame();

    // Asks the cache for what shadePacket will read, without waiting for it, in two steps
    // as the reads depend on each other: the hit triangles' vertex indices as soon as a
    // packet is cast (the next packet's cast overlaps the fetch), then those vertices'
    // stamps and light just before the packet's hits are shaded, all lanes' at once
    // (perf: the lanes' loop stalled on these loads, one lane after another).
    void prefetchTriangles(const RTCRayHit16& packet, const int* valid) const;
    void prefetchVertices(const SurfacePacket& hits) const;

    // How many vertices this frame's light has been stored for (a pass over all: for
    // tests, which check that a frame took this path).
    std::size_t verticesShadedThisFrame() const;

    // A thread's room for the vertices it shades itself.
    struct Scratch {
        std::vector<LightParts> slots;
    };
    Scratch makeScratch() const;

    // Shades the packet's primary hits on meshes in mode gouraud or flat (visibility:
    // lanes * lights, 1 = lit, or nullptr: all lit): out lane i = shade(hits.at(i),
    // lights, visible_i, mode) bit for bit where shaded.on[i] is set; the other lanes
    // (misses, hits that must take the plain path) are the caller's to fill.
    void shadePacket(const SurfacePacket& hits, TraceShading mode, const std::uint8_t* visibility, Scratch& scratch,
                     ShadePacket& out, LaneMask& shaded);

private:
    // The slots of vertex `vertex` of object `index` into `into`: this frame's, stored or
    // shaded now.
    void vertexSlots(std::size_t index, unsigned vertex, LightParts* into);

    const EyeScene& scene;
    const std::vector<TraceLight>& lights;
    bool perLight;        // slot l = light l alone; else one slot, the sum over every light
    std::size_t slotCount;
    std::vector<std::size_t> firstVertex;  // per object: its first entry in stamps
    // stamp 2f + 1: shaded in frame f; 2f: being shaded in frame f; smaller: not yet.
    std::vector<std::uint32_t, image::PlaneAllocator<std::uint32_t>> stamps;
    // LightParts as stored: without its zeroing constructor, so that the plane allocator
    // leaves a vertex's memory unwritten until it is shaded (fresh pages are slow here).
    struct StoredParts {
        glm::vec3 diffuse, specular;
    };
    static_assert(std::is_trivially_default_constructible_v<StoredParts>);
    std::vector<StoredParts, image::PlaneAllocator<StoredParts>> slots;  // slotCount per vertex
    std::uint32_t frame = 0;
};

}  // namespace shadecheck::raytrace
