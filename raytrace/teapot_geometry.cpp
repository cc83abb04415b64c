#include "raytrace/teapot_geometry.h"

namespace shadecheck::raytrace {

namespace {

// Embree hands over N candidate hits (a packet, or 1) with a validity mask (-1 valid);
// setting valid[i] = 0 rejects one. The ray's tfar holds the candidate's distance.
void keepSurfaceHits(const RTCFilterFunctionNArguments* args) {
    const auto* surface = static_cast<const TeapotSurface*>(args->geometryUserPtr);
    const unsigned n = args->N;
    for (unsigned i = 0; i < n; ++i) {
        if (args->valid[i] == 0) continue;
        const glm::dvec3 o(RTCRayN_org_x(args->ray, n, i), RTCRayN_org_y(args->ray, n, i), RTCRayN_org_z(args->ray, n, i));
        const glm::dvec3 d(RTCRayN_dir_x(args->ray, n, i), RTCRayN_dir_y(args->ray, n, i), RTCRayN_dir_z(args->ray, n, i));
        const auto hit = refineTeapotHit(*surface, o, d, RTCHitN_primID(args->hit, n, i), RTCHitN_u(args->hit, n, i),
                                         RTCHitN_v(args->hit, n, i));
        if (!hit || !(hit->t >= RTCRayN_tnear(args->ray, n, i))) args->valid[i] = 0;
    }
}

}  // namespace

void setTeapotFilters(RTCGeometry geometry, const TeapotSurface* surface) {
    // Embree's callbacks take a non-const pointer; ours only read through it.
    rtcSetGeometryUserData(geometry, const_cast<TeapotSurface*>(surface));
    rtcSetGeometryIntersectFilterFunction(geometry, &keepSurfaceHits);
    rtcSetGeometryOccludedFilterFunction(geometry, &keepSurfaceHits);
}

}  // namespace shadecheck::raytrace
