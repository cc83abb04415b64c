#include "raytrace/surface.h"

#include "raytrace/teapot_surface.h"

namespace shadecheck::raytrace {

namespace {

// `exact` on a teapot: each hit on its fine mesh moved onto the Bezier patches, with
// the patches' normal (teapot_surface.h). A hit Newton finds no root for keeps the
// tessellated point and the face's normal (the fine mesh keeps no corner normals,
// eye_scene.h), and is counted (EyeScene::refinements); the filter accepted the hit
// only for a root found from the same inputs, so there are none.
void refineTeapotHits(const EyeScene& scene, const RTCRayHit16& packet, SurfacePacket& out) {
    RefinementCounts counts;
    for (int i = 0; i < packetLanes; ++i) {
        if (!out.object[i] || !out.object[i]->teapot) continue;
        const glm::dvec3 origin(packet.ray.org_x[i], packet.ray.org_y[i], packet.ray.org_z[i]);
        const glm::dvec3 direction(packet.ray.dir_x[i], packet.ray.dir_y[i], packet.ray.dir_z[i]);
        const auto hit = refineTeapotHit(*out.object[i]->teapot, origin, direction, out.primID[i], out.u[i], out.v[i]);
        if (!hit) {
            ++counts.fallback;
            continue;
        }
        ++counts.refined;
        out.position.set(i, glm::vec3(hit->position));
        out.normal.set(i, glm::vec3(hit->normal));
        out.geometricNormal.set(i, glm::vec3(hit->normal));
    }
    scene.countRefinements(counts);
}

}  // namespace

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
    harmless.position = missPosition;
    harmless.normal = harmless.geometricNormal = missNormal;
    set(i, harmless);
    hit.on[i] = 0;
}

void prefetchSurfaces(const EyeScene& scene, const RTCRayHit16& packet, const int* valid) {
    for (int i = 0; i < packetLanes; ++i) {
        if (valid[i] == 0 || packet.hit.geomID[i] == RTC_INVALID_GEOMETRY_ID) continue;
        const EyeObject& object = scene.object(packet.hit.geomID[i]);
        if (object.cornerNormals.empty()) continue;  // an ellipsoid or an exact teapot
        // A 36-byte record may straddle two cache lines: ask for both ends.
        const auto* record = reinterpret_cast<const char*>(&object.cornerNormals[packet.hit.primID[i]]);
        __builtin_prefetch(record);
        __builtin_prefetch(record + sizeof(object.cornerNormals[0]) - 1);
    }
}

// Three passes: what comes from the packet itself, in a vector loop; a lane at a time,
// what each hit's object holds (scattered loads); then one vector loop for the normal.
// Each lane computes the same IEEE operations as scalar code would (see CMakeLists.txt).
SHADECHECK_LANE_CLONES
void surfacePacket(const EyeScene& scene, const RTCRayHit16& packet, const int* valid, TraceShading mode,
                   SurfacePacket& out) {
    LaneVectors face;  // Embree's Ng: the triangle's or the ellipsoid's true normal
    LaneVectors hitPoint;
    for (int i = 0; i < packetLanes; ++i) {
        const glm::vec3 origin(packet.ray.org_x[i], packet.ray.org_y[i], packet.ray.org_z[i]);
        const glm::vec3 direction(packet.ray.dir_x[i], packet.ray.dir_y[i], packet.ray.dir_z[i]);
        hitPoint.set(i, origin + packet.ray.tfar[i] * direction);
        out.hit.on[i] = (valid[i] != 0) & (packet.hit.geomID[i] != RTC_INVALID_GEOMETRY_ID);
    }
    // A miss gets SurfacePacket's harmless point. (A loop apart from the one above: GCC
    // would make that one's loads conditional and then not vectorize it.)
    for (int i = 0; i < packetLanes; ++i) {
        const bool hit = out.hit.on[i] != 0;
        const glm::vec3 origin(packet.ray.org_x[i], packet.ray.org_y[i], packet.ray.org_z[i]);
        const glm::vec3 ng(packet.hit.Ng_x[i], packet.hit.Ng_y[i], packet.hit.Ng_z[i]);
        out.position.set(i, select(hit, hitPoint.at(i), SurfacePacket::missPosition));
        out.viewer.set(i, select(hit, origin, glm::vec3(0.0f)));
        face.set(i, select(hit, ng, SurfacePacket::missNormal));
        out.u[i] = hit ? packet.hit.u[i] : 0.0f;
        out.v[i] = hit ? packet.hit.v[i] : 0.0f;
        out.primID[i] = hit ? packet.hit.primID[i] : 0u;
    }

    // Which object each lane hit.
    const EyeObject* sole = nullptr;
    bool mixed = false;
    for (int i = 0; i < packetLanes; ++i) {
        out.object[i] = out.hit.on[i] != 0 ? &scene.object(packet.hit.geomID[i]) : nullptr;
        if (!out.object[i]) continue;
        mixed = mixed || (sole && sole != out.object[i]);
        sole = out.object[i];
    }
    out.sole = mixed ? nullptr : sole;

    // A miss (and an ellipsoid or an exact teapot, whose corners are not used) gets corners that weights
    // (1, 0, 0) turn into exactly missNormal.
    const glm::vec3 missCorner[3] = {SurfacePacket::missNormal, glm::vec3(0.0f), glm::vec3(0.0f)};
    LaneVectors corner[3];  // the three corner normals a mesh hit interpolates
    LaneMask unitAlready;   // flat: the provoking vertex's normal, unit length already
    LaneMask analytic;      // an ellipsoid: its normal is Ng; an exact teapot's comes later
    if (out.sole && !out.sole->ellipsoid && !out.sole->teapot && mode != TraceShading::flat) {
        // One mesh under the whole packet: its records read without a branch per lane
        // (a miss has primID 0 here and reads a record it then drops).
        const EyeObject::CornerNormals* records = out.sole->cornerNormals.data();
        for (int i = 0; i < packetLanes; ++i) {
            const EyeObject::CornerNormals& n = records[out.primID[i]];
            for (int k = 0; k < 3; ++k) corner[k].set(i, select(out.hit.on[i] != 0, n[k], missCorner[k]));
            unitAlready.on[i] = 0;
            analytic.on[i] = 0;
        }
    } else {
        for (int i = 0; i < packetLanes; ++i) {
            unitAlready.on[i] = 0;
            analytic.on[i] = 0;
            for (int k = 0; k < 3; ++k) corner[k].set(i, missCorner[k]);
            if (!out.object[i]) continue;
            const EyeObject& object = *out.object[i];
            if (object.ellipsoid || object.teapot) {
                analytic.on[i] = 1;
            } else if (mode == TraceShading::flat) {
                unitAlready.on[i] = 1;
                corner[2].set(i, object.normals[object.triangles[out.primID[i]][2]]);
            } else {
                const EyeObject::CornerNormals& n = object.cornerNormals[out.primID[i]];
                for (int k = 0; k < 3; ++k) corner[k].set(i, n[k]);
            }
        }
    }

    for (int i = 0; i < packetLanes; ++i) {
        const float u = out.u[i], v = out.v[i];
        // As GL interpolates eyeNormal (raster/shaders/surface.vert): the transformed
        // normals, not yet unit length.
        const glm::vec3 interpolated =
            (1.0f - u - v) * corner[0].at(i) + u * corner[1].at(i) + v * corner[2].at(i);
        const glm::vec3 ng = face.at(i);
        const glm::vec3 sum =
            select(analytic.on[i] != 0, ng, select(unitAlready.on[i] != 0, corner[2].at(i), interpolated));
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
    if (mode == TraceShading::exact) refineTeapotHits(scene, packet, out);
}

}  // namespace shadecheck::raytrace
