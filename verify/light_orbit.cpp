// The light orbit: the arc's geometry and the renders along it.
#include "verify/light_orbit.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include <glm/glm.hpp>

#include "compare/detector.h"
#include "compare/number_format.h"
#include "image/aov.h"
#include "raster/raster_renderer.h"
#include "raytrace/tracer.h"

namespace shadecheck::verify {

namespace {

// Grows box (x0, y0, x1, y1, inclusive; none yet: nullopt) to take in another.
void growBox(std::optional<std::array<int, 4>>& box, const std::array<int, 4>& more) {
    if (!box) {
        box = more;
        return;
    }
    auto& b = *box;
    b = {std::min(b[0], more[0]), std::min(b[1], more[1]), std::max(b[2], more[2]), std::max(b[3], more[3])};
}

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
            if (compare::specularLuminance(r[i], g[i], b[i]) >= highlightLevel) growBox(box, {x, y, x, y});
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

PeakRange rangeOf(const std::vector<double>& values) {
    if (values.empty()) return {};
    const auto [low, high] = std::minmax_element(values.begin(), values.end());
    return {*low, *high};
}

std::vector<int> orbitLevelCandidates(const scenes::Scene& scene) {
    std::vector<int> levels{scene.tessellationLevel};
    if (!scene.tessellationApplies()) return levels;
    for (int level : {16, 12, 8, 6, 4, 3, 2}) {
        if (level < scene.tessellationLevel) levels.push_back(level);
    }
    return levels;
}

std::vector<int> finerOrbitLevels(const scenes::Scene& scene) {
    std::vector<int> levels;
    if (!scene.tessellationApplies()) return levels;
    for (int level : {4, 6, 8, 12}) {
        if (level > scene.tessellationLevel) levels.push_back(level);
    }
    return levels;
}

OrbitLevelChoice chooseOrbitLevel(const std::vector<int>& candidates,
                                  const std::function<scenes::Scene(int level)>& sceneAt, const LightOrbit& probe) {
    if (candidates.empty()) throw std::invalid_argument("chooseOrbitLevel: no candidate level");
    OrbitLevelChoice choice;
    double widest = -1.0;
    for (int level : candidates) {
        std::vector<double> peaks;
        std::optional<std::array<int, 4>> highlights;
        renderLightOrbit(sceneAt(level), probe, {scenes::ShadingMode::gouraud, scenes::ShadingMode::phong}, false,
                         [&](const OrbitFrame& frame) {
                             peaks.push_back(frame.peakSpecular[0]);
                             if (frame.highlightBox) growBox(highlights, *frame.highlightBox);
                         });
        const PeakRange range = rangeOf(peaks);
        choice.gouraudPeaks.emplace_back(level, range);
        if (range.spread() > widest) {
            widest = range.spread();
            choice.level = level;
            choice.highlights = highlights;
        }
    }
    return choice;
}

namespace {

std::string rangeText(const PeakRange& range) {
    return compare::formatFixed(range.low, 2) + "-" + compare::formatFixed(range.high, 2);
}

}  // namespace

std::string orbitSummary(const PeakRange& gouraud, const PeakRange& phong, const std::optional<PeakRange>& exact,
                         double highlightThreshold) {
    std::string text = "Over the orbit Gouraud's peak specular is " + rangeText(gouraud) + ", Phong's " +
                       rangeText(phong) + (exact ? ", the true surface's " + rangeText(*exact) : "") + ": ";
    if (gouraud.high < highlightThreshold) {
        return text + "Gouraud never shows the highlight (every vertex misses the lobe), Phong does in every frame.";
    }
    if (gouraud.spread() >= popSpread && gouraud.spread() >= 2.0 * phong.spread()) {
        return text + "Gouraud's highlight flares up where a vertex meets the lobe and fades between vertices, "
                      "Phong's glides.";
    }
    return text + "at this tessellation Gouraud's highlight changes little more than Phong's; "
                  "a coarser mesh makes it pop.";
}

}  // namespace shadecheck::verify
