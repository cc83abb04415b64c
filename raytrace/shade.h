// The shared Blinn-Phong formula (shading/blinn_phong.glsl) applied to one hit, per mode.
#pragma once

#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "raytrace/lights.h"
#include "raytrace/surface.h"
#include "raytrace/tracer.h"

namespace shadecheck::raytrace {

// One hit's direct light, split as the AOV layers are (image/aov.h).
struct Shade {
    glm::vec3 color{0.0f};     // emission + ambient + diffuse + specular
    glm::vec3 ambient{0.0f};   // emission + ambient
    glm::vec3 diffuse{0.0f};   // sum over lights
    glm::vec3 specular{0.0f};  // sum over lights
};

// visible[i] == 0 drops light i (it is in shadow); visible == nullptr: every light
// reaches the point. Per mode, each the exact counterpart of a raster mode:
// - phong, exact: the formula at the hit point with the point's shading normal;
// - gouraud: the formula at the triangle's three vertices (eye-space position and
//   normal, E towards the viewer from each vertex), the three results interpolated
//   with the hit's barycentrics, as GL interpolates a vertex shader's outputs;
// - flat: the formula at the provoking (last) vertex only, as GL's `flat`.
// In gouraud and flat a shadowed light is dropped at all three vertices: visibility is
// a property of the hit point (one shadow ray per light per shaded point).
Shade shade(const SurfacePoint& point, const std::vector<TraceLight>& lights, const std::uint8_t* visible,
            TraceShading mode);

// The shared formula's limit on radiance (shading/blinn_phong.glsl, largestRadiance),
// for the sums the tracer adds beyond the formula (mirror terms): each component
// limited to 1e30, so that they cannot overflow to infinity. radiance >= 0, not NaN.
glm::vec3 limitRadiance(glm::vec3 radiance);

}  // namespace shadecheck::raytrace
