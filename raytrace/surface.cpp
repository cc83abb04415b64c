#include "raytrace/surface.h"

namespace shadecheck::raytrace {

SurfacePoint SurfacePacket::at(int i) const {
    SurfacePoint point;
    point.object = object[i];
    point.primID = primID[i];
    point.u = u[i];
    point.v = v[i];
    point.position = position.at(i);
    point.viewer = viewer.at(i);
    point.normal = normal.at(i);
    point.geometricNormal = geometricNormal.at(i);
    return point;
}

void SurfacePacket::set(int i, const SurfacePoint& point) {
    hit.on[i] = 1;
    object[i] = point.object;
    primID[i] = point.primID;
    u[i] = point.u;
    v[i] = point.v;
    position.set(i, point.position);
    viewer.set(i, point.viewer);
    normal.set(i, point.normal);
    geometricNormal.set(i, point.geometricNormal);
}

void SurfacePacket::setMiss(int i) {
    SurfacePoint harmless;
    harmless.position = glm::vec3(0.0f, 0.0f, -1.0f);
    harmless.normal = harmless.geometricNormal = glm::vec3(0.0f, 0.0f, 1.0f);
    set(i, harmless);
    hit.on[i] = 0;
}

void prefetchSurfaces(const EyeScene& scene, const RTCRayHit16& packet, const int* valid) {
    for (int i = 0; i < packetLanes; ++i) {
        if (valid[i] == 0 || packet.hit.geomID[i] == RTC_INVALID_GEOMETRY_ID) continue;
        const EyeObject& object = scene.object(packet.hit.geomID[i]);
        if (object.cornerNormals.empty()) continue;  // an ellipsoid
        // A 36-byte record may straddle two cache lines: ask for both ends.
        const auto* record = reinterpret_cast<const char*>(&object.cornerNormals[packet.hit.primID[i]]);
        __builtin_prefetch(record);
        __builtin_prefetch(record + sizeof(object.cornerNormals[0]) - 1);
    }
}

// Two passes: a lane at a time, what each hit's object holds (the triangle's vertex
// normals: scattered loads); then one vector loop over the lanes for the arithmetic,
// lane by lane the same IEEE operations a scalar loop would do (see CMakeLists.txt).
[[gnu::target_clones("avx512f", "avx2", "default")]]
void surfacePacket(const EyeScene& scene, const RTCRayHit16& packet, const int* valid, TraceShading mode,
                   SurfacePacket& out) {
    LaneVectors shading;   // the shading normal before normalization
    LaneVectors face;      // Embree's Ng: the triangle's or the ellipsoid's true normal
    LaneMask unitAlready;  // flat: the provoking vertex's normal is unit length already
    LaneMask analytic;     // an ellipsoid: its normal is Ng
    for (int i = 0; i < packetLanes; ++i) {
        const bool hit = valid[i] != 0 && packet.hit.geomID[i] != RTC_INVALID_GEOMETRY_ID;
        out.hit.on[i] = hit ? 1 : 0;
        unitAlready.on[i] = 0;
        analytic.on[i] = 0;
        if (!hit) {  // SurfacePacket's harmless point, as setMiss writes it
            out.object[i] = nullptr;
            out.primID[i] = 0;
            out.u[i] = out.v[i] = 0.0f;
            out.position.set(i, glm::vec3(0.0f, 0.0f, -1.0f));
            out.viewer.set(i, glm::vec3(0.0f));
            shading.set(i, glm::vec3(0.0f, 0.0f, 1.0f));
            face.set(i, glm::vec3(0.0f, 0.0f, 1.0f));
            continue;
        }
        const EyeObject& object = scene.object(packet.hit.geomID[i]);
        const unsigned primID = packet.hit.primID[i];
        out.object[i] = &object;
        out.primID[i] = primID;
        out.u[i] = packet.hit.u[i];
        out.v[i] = packet.hit.v[i];
        const glm::vec3 origin(packet.ray.org_x[i], packet.ray.org_y[i], packet.ray.org_z[i]);
        const glm::vec3 direction(packet.ray.dir_x[i], packet.ray.dir_y[i], packet.ray.dir_z[i]);
        out.position.set(i, origin + packet.ray.tfar[i] * direction);
        out.viewer.set(i, origin);
        const glm::vec3 ng(packet.hit.Ng_x[i], packet.hit.Ng_y[i], packet.hit.Ng_z[i]);
        face.set(i, ng);
        if (object.ellipsoid) {
            analytic.on[i] = 1;
            shading.set(i, ng);
            continue;
        }
        if (mode == TraceShading::flat) {
            unitAlready.on[i] = 1;
            shading.set(i, object.normals[object.triangles[primID][2]]);
            continue;
        }
        // As GL interpolates eyeNormal (raster/shaders/surface.vert): the transformed
        // normals, not yet unit length.
        const std::array<glm::vec3, 3>& n = object.cornerNormals[primID];
        const float u = out.u[i], v = out.v[i];
        shading.set(i, (1.0f - u - v) * n[0] + u * n[1] + v * n[2]);
    }
    for (int i = 0; i < packetLanes; ++i) {
        const glm::vec3 sum = shading.at(i);
        const glm::vec3 ng = face.at(i);
        // Vertex normals that cancel (a mesh folded onto itself) leave no direction:
        // fall back to the face's rather than shade with NaN.
        const glm::vec3 unit = select(glm::dot(sum, sum) > 0.0f, glm::normalize(sum), glm::normalize(ng));
        const glm::vec3 normal = select(unitAlready.on[i] != 0, sum, unit);
        // Embree's Ng for a counter-clockwise triangle points the way GL's front face
        // does. Left at Embree's length: only secondary rays need it, and they normalize
        // it. An ellipsoid's is its shading normal.
        const glm::vec3 facing = select(glm::dot(ng, normal) < 0.0f, -ng, ng);
        out.normal.set(i, normal);
        out.geometricNormal.set(i, select(analytic.on[i] != 0, normal, facing));
    }
}

}  // namespace shadecheck::raytrace
