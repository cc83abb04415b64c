#include "raytrace/ellipsoid.h"

#include <cmath>
#include <limits>

namespace shadecheck::raytrace {

Ellipsoid makeEllipsoid(const glm::dmat4& modelView, const scenes::AnalyticSphere& sphere) {
    Ellipsoid e;
    e.eyeToObject = glm::inverse(modelView);
    // Normals transform by the inverse transpose of the linear part: for a tangent t
    // and normal n with n.t = 0 in object space, (M^-T n).(M t) = n.t = 0.
    e.normalToEye = glm::transpose(glm::dmat3(e.eyeToObject));
    e.center = glm::dvec3(sphere.center);
    e.radius = sphere.radius;

    // The image of a ball of radius r under p -> A p + b spans, along eye axis i,
    // r * |row i of A| on each side of the image of its centre (the support function
    // of an ellipsoid). Widened by a relative 1e-6 so float rounding cannot cut it.
    glm::dvec3 c = glm::dvec3(modelView * glm::dvec4(e.center, 1.0));
    glm::dvec3 half;
    for (int i = 0; i < 3; ++i) {
        glm::dvec3 row(modelView[0][i], modelView[1][i], modelView[2][i]);
        half[i] = e.radius * glm::length(row);
    }
    glm::dvec3 pad = (glm::abs(c) + half) * 1e-6 + 1e-30;
    glm::dvec3 lo = c - half - pad;
    glm::dvec3 hi = c + half + pad;
    e.eyeBounds.lower_x = static_cast<float>(lo.x);
    e.eyeBounds.lower_y = static_cast<float>(lo.y);
    e.eyeBounds.lower_z = static_cast<float>(lo.z);
    e.eyeBounds.upper_x = static_cast<float>(hi.x);
    e.eyeBounds.upper_y = static_cast<float>(hi.y);
    e.eyeBounds.upper_z = static_cast<float>(hi.z);
    return e;
}

std::optional<EllipsoidHit> intersect(const Ellipsoid& e, glm::vec3 origin, glm::vec3 direction, float tnear,
                                      float tfar) {
    // Object space: o' = M^-1 o, d' = M^-1 d (d' not unit). |o' + t d' - c|^2 = r^2 is
    //     a t^2 + 2 b t + k = 0,  a = d'.d', b = (o'-c).d', k = |o'-c|^2 - r^2,
    // roots t = (-b -+ sqrt(b^2 - a k)) / a. The pair is computed as q / a and k / q
    // with q = -(b + sign(b) sqrt(disc)), which avoids cancellation when |b| ~ sqrt(disc).
    glm::dvec3 o = glm::dvec3(e.eyeToObject * glm::dvec4(glm::dvec3(origin), 1.0)) - e.center;
    glm::dvec3 d = glm::dmat3(e.eyeToObject) * glm::dvec3(direction);
    double a = glm::dot(d, d);
    double b = glm::dot(o, d);
    double k = glm::dot(o, o) - e.radius * e.radius;
    double disc = b * b - a * k;
    if (!(a > 0.0) || !(disc >= 0.0)) return std::nullopt;
    double q = -(b + std::copysign(std::sqrt(disc), b));
    double t0 = q / a;
    double t1 = q != 0.0 ? k / q : t0;
    if (t0 > t1) std::swap(t0, t1);
    double t = t0;
    if (!(t >= tnear)) t = t1;
    if (!(t >= tnear) || !(t <= tfar)) return std::nullopt;

    glm::dvec3 objectNormal = o + t * d;  // (p' - c), outward; its length r is divided out
    glm::dvec3 n = glm::normalize(e.normalToEye * objectNormal);
    return EllipsoidHit{static_cast<float>(t), glm::vec3(n)};
}

namespace {

void ellipsoidBounds(const RTCBoundsFunctionArguments* args) {
    *args->bounds_o = static_cast<const Ellipsoid*>(args->geometryUserPtr)->eyeBounds;
}

// Embree hands over N rays (a packet, or 1) with a validity mask (-1 active, 0 not).
void ellipsoidIntersect(const RTCIntersectFunctionNArguments* args) {
    const auto* e = static_cast<const Ellipsoid*>(args->geometryUserPtr);
    const unsigned n = args->N;
    RTCRayN* rays = RTCRayHitN_RayN(args->rayhit, n);
    RTCHitN* hits = RTCRayHitN_HitN(args->rayhit, n);
    for (unsigned i = 0; i < n; ++i) {
        if (args->valid[i] == 0) continue;
        glm::vec3 o(RTCRayN_org_x(rays, n, i), RTCRayN_org_y(rays, n, i), RTCRayN_org_z(rays, n, i));
        glm::vec3 d(RTCRayN_dir_x(rays, n, i), RTCRayN_dir_y(rays, n, i), RTCRayN_dir_z(rays, n, i));
        auto hit = intersect(*e, o, d, RTCRayN_tnear(rays, n, i), RTCRayN_tfar(rays, n, i));
        if (!hit) continue;
        RTCRayN_tfar(rays, n, i) = hit->t;
        RTCHitN_Ng_x(hits, n, i) = hit->normal.x;
        RTCHitN_Ng_y(hits, n, i) = hit->normal.y;
        RTCHitN_Ng_z(hits, n, i) = hit->normal.z;
        RTCHitN_u(hits, n, i) = 0.0f;
        RTCHitN_v(hits, n, i) = 0.0f;
        RTCHitN_primID(hits, n, i) = args->primID;
        RTCHitN_geomID(hits, n, i) = args->geomID;
        RTCHitN_instID(hits, n, i, 0) = args->context->instID[0];
    }
}

// Occlusion only needs "some hit in range": Embree's convention is tfar = -inf.
void ellipsoidOccluded(const RTCOccludedFunctionNArguments* args) {
    const auto* e = static_cast<const Ellipsoid*>(args->geometryUserPtr);
    const unsigned n = args->N;
    RTCRayN* rays = args->ray;
    for (unsigned i = 0; i < n; ++i) {
        if (args->valid[i] == 0) continue;
        glm::vec3 o(RTCRayN_org_x(rays, n, i), RTCRayN_org_y(rays, n, i), RTCRayN_org_z(rays, n, i));
        glm::vec3 d(RTCRayN_dir_x(rays, n, i), RTCRayN_dir_y(rays, n, i), RTCRayN_dir_z(rays, n, i));
        if (intersect(*e, o, d, RTCRayN_tnear(rays, n, i), RTCRayN_tfar(rays, n, i))) {
            RTCRayN_tfar(rays, n, i) = -std::numeric_limits<float>::infinity();
        }
    }
}

}  // namespace

RTCGeometry newEllipsoidGeometry(RTCDevice device, const Ellipsoid* ellipsoid) {
    RTCGeometry geometry = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_USER);
    rtcSetGeometryUserPrimitiveCount(geometry, 1);
    // Embree's callbacks take a non-const pointer; ours only read through it.
    rtcSetGeometryUserData(geometry, const_cast<Ellipsoid*>(ellipsoid));
    rtcSetGeometryBoundsFunction(geometry, &ellipsoidBounds, nullptr);
    rtcSetGeometryIntersectFunction(geometry, &ellipsoidIntersect);
    rtcSetGeometryOccludedFunction(geometry, &ellipsoidOccluded);
    return geometry;
}

}  // namespace shadecheck::raytrace
