#include "raytrace/block_tracer.h"

#include <algorithm>
#include <limits>

#include "image/aov.h"
#include "raytrace/ray_check.h"
#include "raytrace/shade.h"

namespace shadecheck::raytrace {

namespace {

constexpr float infinity = std::numeric_limits<float>::infinity();

// Embree's packet layout, one lane at a time. A mask of 0 would miss everything and
// an unset geomID would read as a hit (PLATFORM_FACTS.md), so every field is written.
template <typename Ray16>
void setRay(Ray16& ray, int i, glm::vec3 origin, glm::vec3 direction, float tnear, float tfar) {
    ray.org_x[i] = origin.x;
    ray.org_y[i] = origin.y;
    ray.org_z[i] = origin.z;
    ray.tnear[i] = tnear;
    ray.dir_x[i] = direction.x;
    ray.dir_y[i] = direction.y;
    ray.dir_z[i] = direction.z;
    ray.time[i] = 0.0f;
    ray.tfar[i] = tfar;
    ray.mask[i] = 0xFFFFFFFFu;
    ray.id[i] = static_cast<unsigned>(i);
    ray.flags[i] = 0;
}

void setRayHit(RTCRayHit16& packet, int i, glm::vec3 origin, glm::vec3 direction, float tnear, float tfar) {
    setRay(packet.ray, i, origin, direction, tnear, tfar);
    packet.hit.geomID[i] = RTC_INVALID_GEOMETRY_ID;
    packet.hit.primID[i] = RTC_INVALID_GEOMETRY_ID;
    packet.hit.instID[0][i] = RTC_INVALID_GEOMETRY_ID;
}

glm::vec3 direction(const RTCRayHit16& p, int i) { return {p.ray.dir_x[i], p.ray.dir_y[i], p.ray.dir_z[i]}; }

// Secondary rays leave from just off the surface, on the side they travel to, along
// the geometric normal (not the interpolated one, which can point into the surface
// near silhouettes): a tnear epsilon alone left acne in PLATFORM_FACTS.md's probe.
// Kept within Embree's range (ray_check.h): a hit on its edge would step past it.
glm::vec3 offsetOrigin(const SurfacePacket& points, int i, glm::vec3 side, float offset) {
    glm::vec3 n = glm::normalize(points.geometricNormal.at(i));
    const glm::vec3 origin = points.position.at(i) + offset * (glm::dot(n, side) < 0.0f ? -n : n);
    return glm::clamp(origin, glm::vec3(-largestRayCoordinate), glm::vec3(largestRayCoordinate));
}

// to[i] = from[i] at the lanes with a hit, background elsewhere: one vector loop (a
// masked move in the AVX-512 build). Every lane's value is read, hit or not: GCC keeps
// a conditional load as a branch.
inline void copyHits(const LaneMask& __restrict hit, const float* __restrict from, float background,
                     float* __restrict to) {
    for (int i = 0; i < packetLanes; ++i) {
        const float value = from[i];
        to[i] = hit.on[i] != 0 ? value : background;
    }
}

// The AOV layers of a packet's primary hits, and background where there is none:
// 0 everywhere, ids image::aov::noId.
SHADECHECK_LANE_CLONES
void recordPrimaryHits(const SurfacePacket& surfaces, const ShadePacket& shades, PacketSamples& out) {
    const LaneMask& hit = surfaces.hit;
    auto copyLayer = [&](PacketSamples::Layer layer, const LaneVectors& values) {
        copyHits(hit, values.x, 0.0f, out.values[3 * layer]);
        copyHits(hit, values.y, 0.0f, out.values[3 * layer + 1]);
        copyHits(hit, values.z, 0.0f, out.values[3 * layer + 2]);
    };
    copyLayer(PacketSamples::color, shades.color);
    copyLayer(PacketSamples::ambient, shades.ambient);
    copyLayer(PacketSamples::diffuse, shades.diffuse);
    copyLayer(PacketSamples::specular, shades.specular);
    copyLayer(PacketSamples::normal, surfaces.normal);
    copyLayer(PacketSamples::position, surfaces.position);
    float coverage[packetLanes], depth[packetLanes], primID[packetLanes], objectID[packetLanes];
    for (int i = 0; i < packetLanes; ++i) {
        coverage[i] = 1.0f;
        depth[i] = -surfaces.position.z[i];
        primID[i] = static_cast<float>(surfaces.primID[i]);
    }
    for (int i = 0; i < packetLanes; ++i) {  // a miss has no object to read
        objectID[i] = hit.on[i] != 0 ? static_cast<float>(surfaces.object[i]->id) : image::aov::noId;
    }
    copyHits(hit, coverage, 0.0f, out.values[PacketSamples::coverage]);
    copyHits(hit, depth, 0.0f, out.values[PacketSamples::depth]);
    copyHits(hit, primID, image::aov::noId, out.values[PacketSamples::primitiveId]);
    std::copy(objectID, objectID + packetLanes, out.values[PacketSamples::objectId]);
}

}  // namespace

BlockTracer::BlockTracer(const EyeScene& scene, const std::vector<TraceLight>& lights, const TraceSettings& settings,
                         VertexShades* vertexShades)
    : scene(scene), lights(lights), settings(settings),
      levels(static_cast<std::size_t>(settings.maxDepth < 1 ? 1 : settings.maxDepth) * lanes),
      visibility(lights.size() * lanes, 1), vertexShades(vertexShades),
      vertexScratch(vertexShades ? vertexShades->makeScratch() : VertexShades::Scratch{}) {}

void BlockTracer::castShadows(const SurfacePacket& points, RayCounts& counts) {
    // Shadow rays of one packet leave neighbouring surface points for the same light:
    // as coherent as the primary packet they come from.
    RTCIntersectContext context;
    rtcInitIntersectContext(&context);
    context.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
    for (std::size_t l = 0; l < lights.size(); ++l) {
        alignas(64) int valid[lanes];
        alignas(64) RTCRay16 rays;
        int cast = 0;
        for (int i = 0; i < lanes; ++i) {
            const bool hit = points.hit.on[i] != 0;
            valid[i] = hit ? -1 : 0;
            glm::vec3 o(0.0f), d(0.0f, 0.0f, -1.0f);
            float tfar = 0.0f;
            if (hit) {
                // Leave on the side the shading normal faces: the shading treats the
                // point as facing that way, so visibility is judged from there too.
                o = offsetOrigin(points, i, points.normal.at(i), scene.rayOffset());
                ShadowSegment segment = shadowSegment(lights[l], o);
                d = segment.direction;
                tfar = segment.tfar;
                ++cast;
            }
            setRay(rays, i, o, d, 0.0f, tfar);
        }
        RAYTRACE_CHECK_RAYS16(valid, rays, "rtcOccluded16");
        rtcOccluded16(valid, scene.handle(), &context, &rays);
        counts.shadow += static_cast<std::uint64_t>(cast);
        for (int i = 0; i < lanes; ++i) {
            // Embree marks an occluded ray by setting tfar to -inf.
            if (points.hit.on[i] != 0) {
                visibility[static_cast<std::size_t>(i) * lights.size() + l] = rays.tfar[i] != -infinity;
            }
        }
    }
}

void BlockTracer::castPrimary(const PrimaryRays& rays, float tnear, float tfar, PrimaryHits& hits,
                              RayCounts& counts) const {
    // A primary packet is a 4 x 4 block of neighbouring pixels from one eye: telling
    // Embree so (COHERENT) lets it traverse the packet as one frustum. Measured on the
    // 1M-triangle sphere: 3x the rate of the default (incoherent) packet traversal.
    RTCIntersectContext context;
    rtcInitIntersectContext(&context);
    context.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
    int cast = 0;
    for (int i = 0; i < lanes; ++i) hits.valid[i] = rays.active.on[i] != 0 ? -1 : 0;
    for (int i = 0; i < lanes; ++i) cast += rays.active.on[i] != 0 ? 1 : 0;
    // An inactive lane is not traced, but it too holds a ray (CameraRays::block gives it
    // one): every lane's fields written alike, the loop vectorizes.
    for (int i = 0; i < lanes; ++i) {
        setRayHit(hits.packet, i, glm::vec3(0.0f), rays.direction.at(i), tnear, tfar);
    }
    RAYTRACE_CHECK_RAYS16(hits.valid, hits.packet.ray, "rtcIntersect16 (primary)");
    rtcIntersect16(hits.valid, scene.handle(), &context, &hits.packet);
    counts.primary += static_cast<std::uint64_t>(cast);
    prefetchSurfaces(scene, hits.packet, hits.valid);
    if (vertexShades) vertexShades->prefetchTriangles(hits.packet, hits.valid);
}

void BlockTracer::finish(PrimaryHits& hits, PacketSamples& out, RayCounts& counts) {
    // Mirror rays from curved surfaces scatter: they take the default (incoherent)
    // packet traversal.
    RTCIntersectContext context;
    rtcInitIntersectContext(&context);
    RTCRayHit16& packet = hits.packet;
    int* valid = hits.valid;
    int deepest[lanes];  // the last path level with a surface; -1: the primary ray missed
    for (int& d : deepest) d = -1;
    const int maxDepth = settings.maxDepth < 1 ? 1 : settings.maxDepth;
    for (int depth = 0;; ++depth) {
        surfacePacket(scene, packet, valid, settings.mode, surfaces);
        bool any = false;
        for (int i = 0; i < lanes; ++i) {
            if (surfaces.hit.on[i] == 0) continue;
            any = true;
            deepest[i] = depth;
        }
        if (!any) {
            if (depth == 0) out.setBackground();
            break;
        }
        if (settings.shadows) castShadows(surfaces, counts);

        // Phong and exact shade at the hit: the whole packet at once. Gouraud and flat
        // take a triangle's vertices' light: a primary hit from the frame's shared
        // vertex shades (raytrace/vertex_shades.h), any other lane by lane, shade()
        // shading the vertices (or, on an ellipsoid, the hit) itself.
        const std::uint8_t* visible = settings.shadows ? visibility.data() : nullptr;
        if (settings.mode == TraceShading::phong || settings.mode == TraceShading::exact) {
            shadePacketAtHits(surfaces, lights, visible, shades);
        } else {
            LaneMask fromVertices;
            for (int& on : fromVertices.on) on = 0;
            if (depth == 0 && vertexShades) {
                vertexShades->prefetchVertices(surfaces);
                vertexShades->shadePacket(surfaces, settings.mode, visible, vertexScratch, shades, fromVertices);
            }
            for (int i = 0; i < lanes; ++i) {
                if (surfaces.hit.on[i] == 0 || fromVertices.on[i] != 0) continue;
                shades.set(i, shade(surfaces.at(i), lights,
                                    visible ? visible + static_cast<std::size_t>(i) * lights.size() : nullptr,
                                    settings.mode));
            }
        }
        if (depth == 0) recordPrimaryHits(surfaces, shades, out);
        if (settings.reflection) {
            for (int i = 0; i < lanes; ++i) {
                if (surfaces.hit.on[i] == 0) continue;
                levels[static_cast<std::size_t>(depth) * lanes + i] = {shades.color.at(i),
                                                                       surfaces.object[i]->material.specular};
            }
        }

        // Mirror reflection (hw3): I += specular * I_R, I_R the radiance along the
        // mirror direction R = D - 2 (D.N) N, to maxdepth ray segments in all.
        if (!settings.reflection || depth + 1 >= maxDepth) break;
        int bounces = 0;
        for (int i = 0; i < lanes; ++i) {
            valid[i] = 0;
            if (surfaces.hit.on[i] == 0 || surfaces.object[i]->material.specular == glm::vec3(0.0f)) continue;
            glm::vec3 d = glm::normalize(direction(packet, i));
            glm::vec3 n = surfaces.normal.at(i);
            glm::vec3 r = d - 2.0f * glm::dot(d, n) * n;
            setRayHit(packet, i, offsetOrigin(surfaces, i, r, scene.rayOffset()), r, 0.0f, infinity);
            valid[i] = -1;
            ++bounces;
        }
        if (bounces == 0) break;
        RAYTRACE_CHECK_RAYS16(valid, packet.ray, "rtcIntersect16 (mirror)");
        rtcIntersect16(valid, scene.handle(), &context, &packet);
        counts.reflection += static_cast<std::uint64_t>(bounces);
    }

    // Fold each path back from its deepest surface, as the recursion would:
    // I_d = direct_d + specular_d * I_(d+1), with I = 0 past the last surface (a miss
    // sees the black background). Each product and sum is limited as the formula's
    // own are (limitRadiance): a specular color near float's maximum times a radiance
    // of up to 1e30 would overflow, and the next product with a zero color be NaN.
    for (int i = 0; i < lanes; ++i) {
        if (deepest[i] <= 0) continue;  // no mirror term (or no surface: background)
        glm::vec3 reflected(0.0f);
        for (int d = deepest[i]; d >= 1; --d) {
            const Level& level = levels[static_cast<std::size_t>(d) * lanes + i];
            reflected = limitRadiance(level.color + limitRadiance(level.reflectance * reflected));
        }
        const glm::vec3 mirror = limitRadiance(levels[static_cast<std::size_t>(i)].reflectance * reflected);
        out.set(PacketSamples::color, i, limitRadiance(out.get(PacketSamples::color, i) + mirror));
        // The mirror term is weighted by specular: its layer.
        out.set(PacketSamples::specular, i, limitRadiance(out.get(PacketSamples::specular, i) + mirror));
    }
}

}  // namespace shadecheck::raytrace
