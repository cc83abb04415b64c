// A teapot's fine mesh as Embree geometry that reports only hits on its Bezier surface.
#pragma once

#include <embree3/rtcore.h>

#include "raytrace/teapot_surface.h"

namespace shadecheck::raytrace {

// Filters on the (inflated, see eye_scene.cpp) mesh `geometry`: a candidate hit counts,
// for closest hits and for occlusion alike, only when refineTeapotHit finds the ray's
// root on the surface there with t >= tnear. Otherwise Embree goes on along the ray:
// past the silhouette where the mesh sticks out beyond the surface, past an open edge,
// and past the surface a secondary ray leaves from. *surface must outlive the geometry.
void setTeapotFilters(RTCGeometry geometry, const TeapotSurface* surface);

}  // namespace shadecheck::raytrace
