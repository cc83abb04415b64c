#include "scenes/scene.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <ostream>

namespace shadecheck::scenes {

namespace {

std::ostream& operator<<(std::ostream& out, glm::vec3 v) {
    return out << "(" << v.x << ", " << v.y << ", " << v.z << ")";
}

}  // namespace

std::string SourceLocation::toString() const {
    if (line <= 0) return file;
    std::string text = file + ":" + std::to_string(line);
    if (column > 0) text += ":" + std::to_string(column);
    return text;
}

SceneError::SceneError(SourceLocation location, const std::string& detail)
    : std::runtime_error(location.toString() + ": " + detail), location(std::move(location)), detail(detail) {}

float Light::spotCosCutoff() const {
    constexpr double degreesToRadians = std::numbers::pi / 180.0;
    return static_cast<float>(std::cos(static_cast<double>(spotCutoffDegrees) * degreesToRadians));
}

std::size_t Scene::triangleCount() const {
    std::size_t count = 0;
    for (const Object& object : objects) count += object.mesh.triangleCount();
    return count;
}

float Scene::maxShininess() const {
    float s = 0.0f;
    for (const Object& object : objects) s = std::max(s, object.material.shininess);
    return s;
}

bool Scene::tessellationApplies() const {
    return std::any_of(objects.begin(), objects.end(),
                       [](const Object& o) { return o.kind == ShapeKind::sphere || o.kind == ShapeKind::teapot; });
}

double Scene::lightingScale() const {
    glm::dvec3 material(0.0);
    for (const Object& object : objects) {
        material = glm::max(material, glm::max(glm::dvec3(object.material.diffuse), glm::dvec3(object.material.specular)));
    }
    glm::dvec3 lightSum(0.0);
    for (const Light& light : lights) {
        const double c0 = light.attenuation.x;
        lightSum += glm::dvec3(light.color) * (c0 > 0.0 && c0 < 1.0 ? 1.0 / c0 : 1.0);
    }
    const glm::dvec3 reach = material * lightSum;
    return std::max({reach.x, reach.y, reach.z});
}

std::string_view toString(Dialect dialect) { return dialect == Dialect::hw2 ? "hw2" : "hw3"; }

std::string_view toString(DialectSource source) {
    switch (source) {
    case DialectSource::detected: return "detected";
    case DialectSource::defaulted: return "default: no dialect-specific command";
    case DialectSource::sceneCommand: return "set by 'dialect'";
    case DialectSource::commandLine: return "set by --dialect";
    }
    return "?";
}

std::string_view toString(LightType type) {
    switch (type) {
    case LightType::directional: return "directional";
    case LightType::point: return "point";
    case LightType::spot: return "spot";
    }
    return "?";
}

std::string_view toString(ShapeKind kind) {
    switch (kind) {
    case ShapeKind::triangles: return "triangles";
    case ShapeKind::sphere: return "sphere";
    case ShapeKind::cube: return "cube";
    case ShapeKind::teapot: return "teapot";
    case ShapeKind::obj: return "obj";
    }
    return "?";
}

std::string toString(const Effects& effects) {
    std::string list;
    auto add = [&list](bool on, const char* name) {
        if (on) list += (list.empty() ? "" : ",") + std::string(name);
    };
    add(effects.attenuation, "attenuation");
    add(effects.shadows, "shadows");
    add(effects.reflection, "reflection");
    add(effects.spotLights, "spot");
    return list.empty() ? "none" : list;
}

std::ostream& operator<<(std::ostream& out, const Light& light) {
    out << toString(light.type) << " light, color " << light.color;
    if (light.type == LightType::directional) {
        out << ", towards " << light.direction;
    } else {
        out << ", at " << light.position;
        if (light.isAttenuated()) out << ", attenuation " << light.attenuation;
    }
    if (light.type == LightType::spot) {
        out << ", axis " << light.direction << ", cutoff " << light.spotCutoffDegrees << " deg, exponent "
            << light.spotExponent;
    }
    return out << " (eye space, line " << light.location.line << ")";
}

std::ostream& operator<<(std::ostream& out, const Object& object) {
    out << "object " << object.id << ": " << toString(object.kind) << ", " << object.mesh.triangleCount()
        << " triangles";
    if (object.sphere) out << ", analytic sphere r " << object.sphere->radius << " at " << object.sphere->center;
    return out << " (line " << object.location.line << ")";
}

std::ostream& operator<<(std::ostream& out, const Scene& scene) {
    out << scene.sourceName << ": " << toString(scene.dialect) << ", " << scene.width << "x" << scene.height
        << ", " << scene.lights.size() << " lights, " << scene.objects.size() << " objects, "
        << scene.triangleCount() << " triangles";
    return out;
}

}  // namespace shadecheck::scenes
