// The shared Blinn-Phong formula (shading/blinn_phong.glsl) applied to one hit, per mode.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "raytrace/lanes.h"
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

// A point's diffuse and specular sums over lights (the formula's LightTerms, which only
// shade.cpp may name: it is the one file that compiles the formulas).
struct LightParts {
    glm::vec3 diffuse{0.0f};
    glm::vec3 specular{0.0f};
};

// What the vertex shader of gouraud and flat computes at one mesh vertex (eye-space
// position, unit normal, E towards viewer), before shadows: with perLight, slot l is
// light l's terms alone (lights.size() slots), for sumVisible to add those that reach a
// hit; without, slot 0 is the sum over every light, as shade() adds them unshadowed.
void shadeVertex(const std::vector<TraceLight>& lights, bool perLight, const scenes::Material& m,
                 glm::vec3 position, glm::vec3 normal, glm::vec3 viewer, LightParts* slots);

// The sum of the per-light terms of the lights with visible[l] != 0 (visible == nullptr:
// all), in light order: the same additions, in the same order, as shade() makes.
LightParts sumVisible(const LightParts* perLight, std::size_t count, const std::uint8_t* visible);

// A packet's shades, as structures of arrays.
struct ShadePacket {
    LaneVectors color, ambient, diffuse, specular;
    void set(int i, const Shade& shade);
};

// The light at the three vertices of each lane's triangle, corner k at vertex k.
struct VertexLightPacket {
    LaneVectors diffuse[3], specular[3];
};

// A packet's gouraud or flat hits shaded from their vertices' light, as one vectorized
// loop (mode gouraud weighs the corners (1-u-v, u, v), flat takes the provoking
// corners[2]): lane i is what shade() makes of those corners, bit for bit, with
// points.object[i]'s material (none at a lane without a hit, whose result is for the
// caller to drop); the tests hold it to shade() lane by lane.
void shadePacketFromVertices(const SurfacePacket& points, TraceShading mode, const VertexLightPacket& corners,
                             ShadePacket& out);

// The lanes of one packet at once, for the modes that shade at the hit point (phong,
// exact; any mode on an ellipsoid): out lane i = shade(points.at(i), lights, visible_i,
// mode) bit for bit for each hit lane whose object shadesAtHit in this mode, where
// visible_i is visibility + i * lights.size() (visibility == nullptr: every light
// reaches every point). Every other lane gets the formula at whatever point it holds,
// for the caller to replace or ignore. The formula runs over the 16 lanes as one
// vectorized loop per light (the .glsl is straight-line code; see shade.cpp).
void shadePacketAtHits(const SurfacePacket& points, const std::vector<TraceLight>& lights,
                       const std::uint8_t* visibility, ShadePacket& out);

// Whether shadePacketAtHits shades a point of this object in this mode as shade() does.
bool shadesAtHit(const EyeObject& object, TraceShading mode);

// The shared formula's limit on radiance (shading/blinn_phong.glsl, largestRadiance),
// for the sums the tracer adds beyond the formula (mirror terms): each component
// limited to 1e30, so that they cannot overflow to infinity. radiance >= 0, not NaN.
glm::vec3 limitRadiance(glm::vec3 radiance);

}  // namespace shadecheck::raytrace
