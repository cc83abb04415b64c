// An analytic sphere under its modelview: an ellipsoid in eye space, as Embree user geometry.
#pragma once

#include <optional>

#include <embree3/rtcore.h>
#include <glm/glm.hpp>

#include "scenes/scene.h"

namespace shadecheck::raytrace {

// The hw3 `sphere x y z r` under any affine transform (a scaled, rotated sphere is an
// ellipsoid). The ray is taken into object space, where the surface is the sphere
// |p - c| = r, and the root is the same ray parameter t in both spaces because the
// map is affine. Kept in double: this is the reference surface of `exact` mode.
struct Ellipsoid {
    glm::dmat4 eyeToObject{1.0};   // inverse(view * model)
    glm::dmat3 normalToEye{1.0};   // inverse transpose of the modelview's 3x3 part
    glm::dvec3 center{0.0};        // object space
    double radius = 1.0;
    RTCBounds eyeBounds{};         // conservative eye-space box, for the BVH
};

struct EllipsoidHit {
    float t;            // ray parameter: hit point = origin + t * direction
    glm::vec3 normal;   // eye space, unit, outward
};

Ellipsoid makeEllipsoid(const glm::dmat4& modelView, const scenes::AnalyticSphere& sphere);

// The nearest surface point with tnear <= t <= tfar (Embree's convention), if any.
// A ray that starts inside (a reflection off the inside) finds the far root.
std::optional<EllipsoidHit> intersect(const Ellipsoid& ellipsoid, glm::vec3 origin, glm::vec3 direction,
                                      float tnear, float tfar);

// A user geometry of one primitive whose callbacks read *ellipsoid, which must
// outlive the geometry. The caller attaches and releases it.
RTCGeometry newEllipsoidGeometry(RTCDevice device, const Ellipsoid* ellipsoid);

}  // namespace shadecheck::raytrace
