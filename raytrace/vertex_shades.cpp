#include "raytrace/vertex_shades.h"

#include <algorithm>
#include <atomic>
#include <limits>

namespace shadecheck::raytrace {

namespace {

std::size_t slotsPerVertex(std::size_t lights, bool perLight) { return perLight ? lights : 1; }

std::size_t bytesPerVertex(std::size_t lights, bool perLight) {
    return sizeof(std::uint32_t) + slotsPerVertex(lights, perLight) * sizeof(LightParts);
}

bool keepsEachLight(std::size_t vertices, std::size_t lights, bool shadows, std::size_t limit) {
    return shadows && vertices * bytesPerVertex(lights, true) <= limit;
}

std::size_t vertexCount(const EyeScene& scene) {
    std::size_t n = 0;
    for (std::size_t i = 0; i < scene.objectCount(); ++i) n += scene.object(static_cast<unsigned>(i)).positions.size();
    return n;
}

}  // namespace

std::size_t VertexShades::bytes(std::size_t vertices, std::size_t lights, bool shadows) {
    return vertices * bytesPerVertex(lights, keepsEachLight(vertices, lights, shadows, perLightLimitBytes));
}

VertexShades::VertexShades(const EyeScene& scene, const std::vector<TraceLight>& lights, bool shadows,
                           std::size_t perLightLimit)
    : scene(scene), lights(lights) {
    const std::size_t vertices = vertexCount(scene);
    perLight = keepsEachLight(vertices, lights.size(), shadows, perLightLimit);
    slotCount = slotsPerVertex(lights.size(), perLight);
    firstVertex.reserve(scene.objectCount());
    std::size_t first = 0;
    for (std::size_t i = 0; i < scene.objectCount(); ++i) {
        firstVertex.push_back(first);
        first += scene.object(static_cast<unsigned>(i)).positions.size();
    }
    stamps.assign(vertices, 0u);
    slots.resize(vertices * slotCount);
}

void VertexShades::beginFrame() {
    // Stamps 2f and 2f + 1 must stay above every older frame's: past the last frame
    // that fits, start over from stamps of 0.
    if (frame >= std::numeric_limits<std::uint32_t>::max() / 2 - 1) {
        std::fill(stamps.begin(), stamps.end(), 0u);
        frame = 0;
    }
    ++frame;
}

void VertexShades::prefetchTriangles(const RTCRayHit16& packet, const int* valid) const {
    for (int i = 0; i < packetLanes; ++i) {
        if (valid[i] == 0 || packet.hit.geomID[i] == RTC_INVALID_GEOMETRY_ID) continue;
        const EyeObject& object = scene.object(packet.hit.geomID[i]);
        if (!object.triangles.empty()) __builtin_prefetch(&object.triangles[packet.hit.primID[i]]);
    }
}

void VertexShades::prefetchVertices(const SurfacePacket& hits) const {
    for (int i = 0; i < packetLanes; ++i) {
        if (hits.hit.on[i] == 0 || hits.object[i]->triangles.empty()) continue;
        const EyeObject& object = *hits.object[i];
        const std::size_t first = firstVertex[static_cast<std::size_t>(&object - &scene.object(0))];
        const glm::uvec3 tri = object.triangles[hits.primID[i]];
        for (int k = 0; k < 3; ++k) {
            __builtin_prefetch(&stamps[first + tri[k]]);
            __builtin_prefetch(slots.data() + (first + tri[k]) * slotCount);
        }
    }
}

std::size_t VertexShades::verticesShadedThisFrame() const {
    return static_cast<std::size_t>(std::count(stamps.begin(), stamps.end(), 2 * frame + 1));
}

VertexShades::Scratch VertexShades::makeScratch() const {
    Scratch scratch;
    scratch.slots.resize(3 * slotCount);
    return scratch;
}

void VertexShades::vertexSlots(std::size_t index, unsigned vertex, LightParts* into) {
    const EyeObject& object = scene.object(static_cast<unsigned>(index));
    const std::size_t entry = firstVertex[index] + vertex;
    StoredParts* stored = slots.data() + entry * slotCount;
    const std::uint32_t claimed = 2 * frame, shaded = 2 * frame + 1;
    std::atomic_ref<std::uint32_t> stamp(stamps[entry]);
    std::uint32_t seen = stamp.load(std::memory_order_acquire);
    if (seen == shaded) {
        for (std::size_t k = 0; k < slotCount; ++k) into[k] = {stored[k].diffuse, stored[k].specular};
        return;
    }
    // The primary ray leaves the eye at the origin: E = normalize(0 - P), as shade() has it.
    shadeVertex(lights, perLight, object.material, object.positions[vertex], object.normals[vertex], glm::vec3(0.0f),
                into);
    if (seen != claimed && stamp.compare_exchange_strong(seen, claimed, std::memory_order_relaxed)) {
        for (std::size_t k = 0; k < slotCount; ++k) stored[k] = {into[k].diffuse, into[k].specular};
        stamp.store(shaded, std::memory_order_release);
    }
}

void VertexShades::shadePacket(const SurfacePacket& hits, TraceShading mode, const std::uint8_t* visibility,
                               Scratch& scratch, ShadePacket& out, LaneMask& shaded) {
    VertexLightPacket corners;
    for (int i = 0; i < packetLanes; ++i) {
        shaded.on[i] = 0;
        for (int k = 0; k < 3; ++k) {  // what a lane left out computes on: no light
            corners.diffuse[k].set(i, glm::vec3(0.0f));
            corners.specular[k].set(i, glm::vec3(0.0f));
        }
        if (hits.hit.on[i] == 0 || shadesAtHit(*hits.object[i], mode)) continue;
        const std::uint8_t* visible = visibility ? visibility + static_cast<std::size_t>(i) * lights.size() : nullptr;
        const bool allVisible = !visible || std::all_of(visible, visible + lights.size(),
                                                        [](std::uint8_t reaches) { return reaches != 0; });
        if (!perLight && !allVisible) continue;
        const EyeObject& object = *hits.object[i];
        const std::size_t index = static_cast<std::size_t>(&object - &scene.object(0));  // objects are one vector
        const glm::uvec3 tri = object.triangles[hits.primID[i]];
        for (int k = mode == TraceShading::flat ? 2 : 0; k < 3; ++k) {
            LightParts* vertex = scratch.slots.data() + static_cast<std::size_t>(k) * slotCount;
            vertexSlots(index, tri[k], vertex);
            const LightParts corner = perLight ? sumVisible(vertex, lights.size(), visible) : vertex[0];
            corners.diffuse[k].set(i, corner.diffuse);
            corners.specular[k].set(i, corner.specular);
        }
        shaded.on[i] = 1;
    }
    shadePacketFromVertices(hits, mode, corners, out);
}

}  // namespace shadecheck::raytrace
