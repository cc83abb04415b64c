// The light orbit: the arc's geometry and the renders along it.
#include "verify/light_orbit.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include <glm/glm.hpp>

#include "compare/detector.h"
#include "image/aov.h"
#include "raster/raster_renderer.h"
#include "raytrace/tracer.h"

namespace shadecheck::verify {

namespace {

// Grows box (x0, y0, x1, y1) by the pixels of frame whose specular luminance reaches
// highlightLevel.
void addHighlights(const image::Frame& frame, std::optional<std::array<int, 4>>& box) {
    std::span<const float> r = frame.channel(image::aov::specular[0]);
    std::span<const float> g = frame.channel(image::aov::specular[1]);
    std::span<const float> b = frame.channel(image::aov::specular[2]);
    for (int y = 0; y < frame.height(); ++y) {
        for (int x = 0; x < frame.width(); ++x) {
            const std::size_t i = static_cast<std::size_t>(y) * static_cast<std::size_t>(frame.width()) +
                                  static_cast<std::size_t>(x);
            if (compare::specularLuminance(r[i], g[i], b[i]) < highlightLevel) continue;
            if (!box) box = std::array<int, 4>{x, y, x, y};
            auto& [x0, y0, x1, y1] = *box;
            x0 = std::min(x0, x);
            y0 = std::min(y0, y);
            x1 = std::max(x1, x);
            y1 = std::max(y1, y);
        }
    }
}

// v turned by angle about eye-space +y: x' = x cos + z sin, z' = z cos - x sin, which
// takes +z (azimuth 0, towards the eye) to +x (azimuth 90 degrees, the right) for a
// quarter turn. In double, rounded once.
glm::vec3 turned(const glm::vec3& v, double angle) {
    const double c = std::cos(angle), s = std::sin(angle);
    return glm::vec3(glm::dvec3(v.x * c + v.z * s, v.y, v.z * c - v.x * s));
}

}  // namespace

void validate(const LightOrbit& orbit) {
    if (orbit.frames < 1 || orbit.frames > 1000) {
        throw std::invalid_argument("--orbit-light: expected 1..1000 frames, got " + std::to_string(orbit.frames));
    }
    if (!(orbit.maxAzimuthDegrees > 0.0 && orbit.maxAzimuthDegrees <= 180.0)) {
        throw std::invalid_argument("orbit: the largest azimuth must be in (0, 180] degrees");
    }
}

double orbitAzimuthDegrees(const LightOrbit& orbit, int frame) {
    if (orbit.frames <= 1) return 0.0;
    return -orbit.maxAzimuthDegrees + 2.0 * orbit.maxAzimuthDegrees * frame / (orbit.frames - 1);
}

scenes::Light orbitLight(const scenes::Light& light, const glm::vec3& center, double azimuthDegrees) {
    // The azimuth the light has now, about the vertical axis through center: from the
    // direction towards it (a directional light's is its direction).
    const glm::vec3 toLight = light.type == scenes::LightType::directional ? light.direction : light.position - center;
    if (toLight.x == 0.0f && toLight.z == 0.0f) return light;  // on the axis
    const double now = std::atan2(static_cast<double>(toLight.x), static_cast<double>(toLight.z));
    const double turn = azimuthDegrees * std::numbers::pi / 180.0 - now;
    scenes::Light out = light;
    if (light.type == scenes::LightType::directional) {
        out.direction = glm::normalize(turned(light.direction, turn));
    } else {
        out.position = center + turned(light.position - center, turn);
        if (light.type == scenes::LightType::spot) out.direction = glm::normalize(turned(light.direction, turn));
    }
    return out;
}

void renderLightOrbit(const scenes::Scene& scene, const LightOrbit& orbit,
                      const std::vector<scenes::ShadingMode>& modes, bool traceExact,
                      const std::function<void(const OrbitFrame&)>& sink,
                      const std::function<void(std::size_t, std::size_t)>& progress) {
    validate(orbit);
    if (scene.lights.empty()) throw std::invalid_argument(scene.sourceName + ": the orbit needs a light to move");
    const glm::vec3 center(scene.camera.view * glm::vec4(scene.camera.center, 1.0f));
    scenes::Scene moved = scene;
    raster::RasterRenderer raster;
    raytrace::TraceOptions exact;
    exact.shading = raytrace::TraceShading::exact;
    exact.allowedEffects = raster::RasterRenderer::renderedEffects();
    for (int i = 0; i < orbit.frames; ++i) {
        OrbitFrame frame;
        frame.index = i;
        frame.azimuthDegrees = orbitAzimuthDegrees(orbit, i);
        moved.lights[0] = orbitLight(scene.lights[0], center, frame.azimuthDegrees);
        for (scenes::ShadingMode mode : modes) {
            frame.renders.emplace_back(mode, raster.render(moved, mode));
            frame.peakSpecular.push_back(compare::peakSpecularLuminance(frame.renders.back().second));
            addHighlights(frame.renders.back().second, frame.highlightBox);
        }
        if (traceExact) frame.exactPeakSpecular = compare::peakSpecularLuminance(raytrace::trace(moved, exact));
        sink(frame);
        if (progress) progress(static_cast<std::size_t>(i + 1), static_cast<std::size_t>(orbit.frames));
    }
}

}  // namespace shadecheck::verify
