#include "raytrace/lights.h"

#include <cmath>
#include <limits>

namespace shadecheck::raytrace {

std::vector<TraceLight> prepareLights(const std::vector<scenes::Light>& lights, const scenes::Effects& simulated) {
    std::vector<TraceLight> prepared;
    prepared.reserve(lights.size());
    for (const scenes::Light& light : lights) {
        TraceLight t;
        t.position = light.position;
        t.direction = light.direction;
        t.color = light.color;
        if (light.type == scenes::LightType::directional) {
            t.kind = TraceLight::Kind::directional;
        } else {
            bool attenuated = simulated.attenuation && light.isAttenuated();
            if (attenuated) t.attenuation = light.attenuation;
            if (light.type == scenes::LightType::spot && simulated.spotLights) {
                t.kind = TraceLight::Kind::spot;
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
    if (light.kind == TraceLight::Kind::directional) {
        return {light.direction, std::numeric_limits<float>::infinity()};
    }
    return {light.position - origin, 1.0f};
}

}  // namespace shadecheck::raytrace
