// A ray's hit turned into the surface point that the shading of each mode needs.
#pragma once

#include <glm/glm.hpp>

#include "raytrace/eye_scene.h"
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

// The normal each mode shades with (the AOV N layer shows it):
// - phong, gouraud, exact on a mesh: (1-u-v) n0 + u n1 + v n2, renormalized, from the
//   eye-space vertex normals; Embree's u, v are barycentrics of the hit point in eye
//   space, which is what GL's perspective-correct interpolation computes from the
//   screen position, so the two engines interpolate the same weights. (Gouraud shades
//   with vertex normals; this one is for reflection rays and the N layer.)
// - flat: the provoking (last) vertex's normal, as GL's `flat` qualifier takes it;
// - an ellipsoid (exact): the analytic normal Embree's user geometry returned as Ng.
// geometricNormal orients the triangle's or ellipsoid's true normal to the side of the
// shading normal: secondary rays leave from that side (see frame_loop.cpp).
SurfacePoint surfacePoint(const EyeObject& object, unsigned primID, float u, float v, glm::vec3 ng,
                          glm::vec3 origin, glm::vec3 direction, float t, TraceShading mode);

}  // namespace shadecheck::raytrace
