#include "raytrace/lights.h"

#include <cmath>
#include <limits>

#include "raytrace/ray_check.h"
#include "scenes/light_order.h"

namespace shadecheck::raytrace {

std::vector<TraceLight> prepareLights(const std::vector<scenes::Light>& lights, const scenes::Effects& simulated) {
    std::vector<TraceLight> prepared;
    prepared.reserve(lights.size());
    for (std::size_t index : scenes::lightSumOrder(lights)) {
        const scenes::Light& light = lights[index];
        TraceLight t;
        t.position = light.position;
        t.direction = light.direction;
        t.color = light.color;
        if (light.type == scenes::LightType::directional) {
            t.kind = TraceLight::Kind::directional;
        } else {
            const bool attenuated = simulated.attenuation;
            if (attenuated) t.attenuation = light.attenuation;
            if (light.type == scenes::LightType::spot && simulated.spotLights) {
                t.kind = attenuated ? TraceLight::Kind::attenuatedSpot : TraceLight::Kind::spot;
                t.cosCutoff = light.spotCosCutoff();
                t.spotExponent = light.spotExponent;
            } else {
                t.kind = attenuated ? TraceLight::Kind::attenuatedPoint : TraceLight::Kind::point;
            }
        }
        prepared.push_back(t);
    }
    return prepared;
}

ShadowSegment shadowSegment(const TraceLight& light, glm::vec3 origin) {
    constexpr float infinity = std::numeric_limits<float>::infinity();
    if (light.kind == TraceLight::Kind::directional) return {light.direction, infinity};
    const glm::vec3 offset = light.position - origin;
    const bool inRange = std::abs(offset.x) <= largestRayCoordinate && std::abs(offset.y) <= largestRayCoordinate &&
                         std::abs(offset.z) <= largestRayCoordinate;  // false for an overflowed offset
    if (inRange) return {offset, 1.0f};
    // Farther than 1.8e18 on some axis: in double, where neither the offset (up to
    // 2 FLT_MAX) nor its squared length overflows; distance > 1.8e18, so no division by 0.
    const glm::dvec3 far = glm::dvec3(light.position) - glm::dvec3(origin);
    const double distance = glm::length(far);
    const glm::vec3 direction(far / distance);
    constexpr double largestFloat = std::numeric_limits<float>::max();
    return {direction, distance <= largestFloat ? static_cast<float>(distance) : infinity};
}

}  // namespace shadecheck::raytrace
