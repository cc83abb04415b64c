// The scene's eye-space lights as the tracer evaluates them, and shadow-ray segments.
#pragma once

#include <vector>

#include <glm/glm.hpp>

#include "scenes/scene.h"

namespace shadecheck::raytrace {

// One light with the effects decided: a term the trace does not simulate is not
// computed at all (SCENE_LANGUAGE.md, "Effects"), so the shading picks the formula
// once here instead of per pixel. The kinds are the formula's light samples, one each
// (shading/blinn_phong.glsl), chosen as the shader chooses them (raster/shaders/
// lighting.glsl): attenuation is the scene's effect, so with it every point and spot
// light is attenuated by its own coefficients ((1, 0, 0) for a light declared without).
struct TraceLight {
    enum class Kind { directional, point, attenuatedPoint, spot, attenuatedSpot };
    Kind kind = Kind::point;
    glm::vec3 position{0.0f};     // eye space (point and spot)
    glm::vec3 direction{0.0f};    // unit: towards the light (directional), along the beam (spot)
    glm::vec3 color{0.0f};
    glm::vec3 attenuation{1.0f, 0.0f, 0.0f};  // c0 c1 c2; (1, 0, 0) when not simulated
    float cosCutoff = -1.0f;      // spot only
    float spotExponent = 0.0f;    // spot only
};

// With effects.attenuation off, point and spot lights shine unattenuated; with
// effects.spotLights off, a spot light shines as a (possibly attenuated) point light.
// cosCutoff = cos(cutoff) is computed in double and rounded once, so it is the float
// nearest the true cosine: the rasterizer must pass the same float (shading/
// blinn_phong.glsl: "compute it once on the CPU, so both engines test against the
// same float").
// In the order both engines sum the lights (scenes/light_order.h: directional, point,
// spot, each kind in scene order), which the shading follows light by light.
std::vector<TraceLight> prepareLights(const std::vector<scenes::Light>& lights, const scenes::Effects& simulated);

// The shadow ray from origin towards a light: origin + t * direction, 0 < t < tfar,
// a ray Embree takes (raytrace/ray_check.h) for any finite origin within its range and
// any finite light. A point or spot light is only hidden by surfaces closer than
// itself: direction is the unnormalized offset to the light and tfar = 1, so t = 1 is
// the light; where the offset has a coordinate beyond Embree's range (a light farther
// than about 1e18), the unit direction (in double) and tfar = the distance. A light
// whose distance is beyond float's range, and a directional light, are at infinity:
// the unit direction and tfar = infinity (docs/PRECISION.md, section 8).
struct ShadowSegment {
    glm::vec3 direction;
    float tfar;
};
ShadowSegment shadowSegment(const TraceLight& light, glm::vec3 origin);

}  // namespace shadecheck::raytrace
