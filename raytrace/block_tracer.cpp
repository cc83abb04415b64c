#include "raytrace/block_tracer.h"

#include <limits>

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

glm::vec3 origin(const RTCRayHit16& p, int i) { return {p.ray.org_x[i], p.ray.org_y[i], p.ray.org_z[i]}; }
glm::vec3 direction(const RTCRayHit16& p, int i) { return {p.ray.dir_x[i], p.ray.dir_y[i], p.ray.dir_z[i]}; }

// Secondary rays leave from just off the surface, on the side they travel to, along
// the geometric normal (not the interpolated one, which can point into the surface
// near silhouettes): a tnear epsilon alone left acne in PLATFORM_FACTS.md's probe.
glm::vec3 offsetOrigin(const SurfacePoint& point, glm::vec3 side, float offset) {
    glm::vec3 n = glm::normalize(point.geometricNormal);
    return point.position + offset * (glm::dot(n, side) < 0.0f ? -n : n);
}

}  // namespace

BlockTracer::BlockTracer(const EyeScene& scene, const std::vector<TraceLight>& lights, const TraceSettings& settings)
    : scene(scene), lights(lights), settings(settings),
      levels(static_cast<std::size_t>(settings.maxDepth < 1 ? 1 : settings.maxDepth) * lanes),
      visibility(lights.size() * lanes, 1) {}

void BlockTracer::castShadows(const SurfacePoint* points, const bool* hit, RayCounts& counts) {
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
            valid[i] = hit[i] ? -1 : 0;
            glm::vec3 o(0.0f), d(0.0f, 0.0f, -1.0f);
            float tfar = 0.0f;
            if (hit[i]) {
                // Leave on the side the shading normal faces: the shading treats the
                // point as facing that way, so visibility is judged from there too.
                o = offsetOrigin(points[i], points[i].normal, scene.rayOffset());
                ShadowSegment segment = shadowSegment(lights[l], o);
                d = segment.direction;
                tfar = segment.tfar;
                ++cast;
            }
            setRay(rays, i, o, d, 0.0f, tfar);
        }
        rtcOccluded16(valid, scene.handle(), &context, &rays);
        counts.shadow += static_cast<std::uint64_t>(cast);
        for (int i = 0; i < lanes; ++i) {
            // Embree marks an occluded ray by setting tfar to -inf.
            if (hit[i]) visibility[static_cast<std::size_t>(i) * lights.size() + l] = rays.tfar[i] != -infinity;
        }
    }
}

void BlockTracer::trace(const glm::vec3* directions, const bool* active, float tnear, float tfar, PacketSamples& out,
                        RayCounts& counts) {
    // A primary packet is a 4 x 4 block of neighbouring pixels from one eye: telling
    // Embree so (COHERENT) lets it traverse the packet as one frustum. Measured on the
    // 1M-triangle sphere: 3x the rate of the default (incoherent) packet traversal.
    // Mirror rays from curved surfaces scatter, so they go back to the default below.
    RTCIntersectContext primaryContext;
    rtcInitIntersectContext(&primaryContext);
    primaryContext.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
    RTCIntersectContext context;
    rtcInitIntersectContext(&context);
    alignas(64) int valid[lanes];
    alignas(64) RTCRayHit16 packet;
    int cast = 0;
    for (int i = 0; i < lanes; ++i) {
        valid[i] = active[i] ? -1 : 0;
        cast += active[i] ? 1 : 0;
        setRayHit(packet, i, glm::vec3(0.0f), active[i] ? directions[i] : glm::vec3(0.0f, 0.0f, -1.0f), tnear, tfar);
    }
    rtcIntersect16(valid, scene.handle(), &primaryContext, &packet);
    counts.primary += static_cast<std::uint64_t>(cast);

    int deepest[lanes];  // the last path level with a surface; -1: the primary ray missed
    for (int& d : deepest) d = -1;
    bool hit[lanes];
    const int maxDepth = settings.maxDepth < 1 ? 1 : settings.maxDepth;
    for (int depth = 0;; ++depth) {
        bool any = false;
        for (int i = 0; i < lanes; ++i) {
            hit[i] = valid[i] != 0 && packet.hit.geomID[i] != RTC_INVALID_GEOMETRY_ID;
            if (!hit[i]) continue;
            any = true;
            deepest[i] = depth;
            glm::vec3 ng(packet.hit.Ng_x[i], packet.hit.Ng_y[i], packet.hit.Ng_z[i]);
            points[i] = surfacePoint(scene.object(packet.hit.geomID[i]), packet.hit.primID[i], packet.hit.u[i],
                                     packet.hit.v[i], ng, origin(packet, i), direction(packet, i),
                                     packet.ray.tfar[i], settings.mode);
        }
        if (!any) break;
        if (settings.shadows) castShadows(points.data(), hit, counts);

        // Phong and exact shade at the hit: the whole packet at once. Gouraud and flat
        // shade a triangle's vertices, lane by lane.
        const std::uint8_t* visible = settings.shadows ? visibility.data() : nullptr;
        Shade shades[lanes];
        bool atHit[lanes];
        bool anyAtHit = false;
        for (int i = 0; i < lanes; ++i) {
            atHit[i] = hit[i] && shadesAtHit(*points[i].object, settings.mode);
            anyAtHit = anyAtHit || atHit[i];
        }
        if (anyAtHit) shadePacketAtHits(points.data(), atHit, lights, visible, shades);
        for (int i = 0; i < lanes; ++i) {
            if (!hit[i] || atHit[i]) continue;
            shades[i] = shade(points[i], lights, visible ? visible + static_cast<std::size_t>(i) * lights.size() : nullptr,
                              settings.mode);
        }

        for (int i = 0; i < lanes; ++i) {
            if (!hit[i]) continue;
            const SurfacePoint& p = points[i];
            const Shade& s = shades[i];
            if (settings.reflection) levels[static_cast<std::size_t>(depth) * lanes + i] = {s.color, p.object->material.specular};
            if (depth == 0) {
                out.set(PacketSamples::color, i, s.color);
                out.set(PacketSamples::ambient, i, s.ambient);
                out.set(PacketSamples::diffuse, i, s.diffuse);
                out.set(PacketSamples::specular, i, s.specular);
                out.set(PacketSamples::normal, i, p.normal);
                out.set(PacketSamples::position, i, p.position);
                out.values[PacketSamples::coverage][i] = 1.0f;
                out.values[PacketSamples::depth][i] = -p.position.z;
                out.values[PacketSamples::primitiveId][i] = static_cast<float>(p.primID);
                out.values[PacketSamples::objectId][i] = static_cast<float>(p.object->id);
            }
        }

        // Mirror reflection (hw3): I += specular * I_R, I_R the radiance along the
        // mirror direction R = D - 2 (D.N) N, to maxdepth ray segments in all.
        if (!settings.reflection || depth + 1 >= maxDepth) break;
        int bounces = 0;
        for (int i = 0; i < lanes; ++i) {
            valid[i] = 0;
            if (!hit[i] || points[i].object->material.specular == glm::vec3(0.0f)) continue;
            glm::vec3 d = glm::normalize(direction(packet, i));
            glm::vec3 n = points[i].normal;
            glm::vec3 r = d - 2.0f * glm::dot(d, n) * n;
            setRayHit(packet, i, offsetOrigin(points[i], r, scene.rayOffset()), r, 0.0f, infinity);
            valid[i] = -1;
            ++bounces;
        }
        if (bounces == 0) break;
        rtcIntersect16(valid, scene.handle(), &context, &packet);
        counts.reflection += static_cast<std::uint64_t>(bounces);
    }

    // Fold each path back from its deepest surface, as the recursion would:
    // I_d = direct_d + specular_d * I_(d+1), with I = 0 past the last surface (a miss
    // sees the black background). Each product and sum is limited as the formula's
    // own are (limitRadiance): a specular color near float's maximum times a radiance
    // of up to 1e30 would overflow, and the next product with a zero color be NaN.
    for (int i = 0; i < lanes; ++i) {
        if (deepest[i] < 0) {  // the primary ray missed, or the lane has no pixel
            out.setBackground(i);
            continue;
        }
        if (deepest[i] == 0) continue;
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
