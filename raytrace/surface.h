// A packet's ray hits turned into the surface points that the shading of each mode needs.
#pragma once

#include <embree3/rtcore.h>
#include <glm/glm.hpp>

#include "raytrace/eye_scene.h"
#include "raytrace/lanes.h"
#include "raytrace/tracer.h"

namespace shadecheck::raytrace {

// Where a ray hit, in eye space.
struct SurfacePoint {
    const EyeObject* object = nullptr;
    unsigned primID = 0;     // triangle index in the object's mesh (0 for an ellipsoid)
    float u = 0.0f;          // Embree's barycentrics: P = (1-u-v) p0 + u p1 + v p2
    float v = 0.0f;
    glm::vec3 position{0.0f};        // origin + t * direction: the exact hit point
    glm::vec3 viewer{0.0f};          // where the ray came from: the eye (0) or a mirror point
    glm::vec3 normal{0.0f};          // unit; the normal this mode shades with
    glm::vec3 geometricNormal{0.0f}; // the surface's own (any length), turned to normal's side
};

// The surface points of a packet's 16 lanes, as structures of arrays. A lane without a
// hit holds a harmless point (at z = -1, facing the eye at the origin, object null), so
// that a vector loop over all lanes computes finite values there and drops them.
struct SurfacePacket {
    LaneMask hit;
    const EyeObject* object[packetLanes];
    unsigned primID[packetLanes];
    float u[packetLanes];
    float v[packetLanes];
    LaneVectors position, viewer, normal, geometricNormal;
    // The object that every hit lane hit, when they all hit the same one (the usual case:
    // the packet covers 4 x 4 neighbouring pixels); null when they differ or none hit.
    const EyeObject* sole = nullptr;

    // The harmless point of a lane without a hit: its position and its normals.
    static constexpr glm::vec3 missPosition{0.0f, 0.0f, -1.0f};
    static constexpr glm::vec3 missNormal{0.0f, 0.0f, 1.0f};

    SurfacePoint at(int i) const;
    void set(int i, const SurfacePoint& point);  // a hit
    void setMiss(int i);
};

// The hits of `packet` (lanes with valid[i] != 0 and a geometry hit) in `out`, with the
// normal each mode shades with (the AOV N layer shows it):
// - phong, gouraud, exact on a mesh: (1-u-v) n0 + u n1 + v n2, renormalized, from the
//   eye-space vertex normals; Embree's u, v are barycentrics of the hit point in eye
//   space, which is what GL's perspective-correct interpolation computes from the
//   screen position, so the two engines interpolate the same weights. (Gouraud shades
//   with vertex normals; this one is for reflection rays and the N layer.)
// - flat: the provoking (last) vertex's normal, as GL's `flat` qualifier takes it;
// - an ellipsoid (exact): the analytic normal Embree's user geometry returned as Ng;
// - a teapot (exact): the hit refined onto its Bezier patches (teapot_surface.h):
//   position and normal (also geometricNormal) are the surface's, primID, u, v the mesh's.
// geometricNormal orients the triangle's or ellipsoid's true normal to the side of the
// shading normal: secondary rays leave from that side (see block_tracer.cpp).
void surfacePacket(const EyeScene& scene, const RTCRayHit16& packet, const int* valid, TraceShading mode,
                   SurfacePacket& out);

// Asks the cache for what surfacePacket will read for these hits (each hit triangle's
// corner normals), without waiting for it.
void prefetchSurfaces(const EyeScene& scene, const RTCRayHit16& packet, const int* valid);

}  // namespace shadecheck::raytrace
