#include "raytrace/shade.h"

// The one translation unit of raytrace/ that compiles the shared formulas: the .glsl
// defines ordinary (non-inline) functions, so a second including file in the same
// program would define them twice.
#include "shading/shading.h"

namespace shadecheck::raytrace {

namespace {

namespace sh = shadecheck::shading;

sh::LightSample sampleLight(const TraceLight& light, glm::vec3 surface) {
    switch (light.kind) {
    case TraceLight::Kind::directional: return sh::directionalLight(light.direction, light.color);
    case TraceLight::Kind::point: return sh::pointLight(light.position, light.color, surface);
    case TraceLight::Kind::attenuatedPoint:
        return sh::attenuatedPointLight(light.position, light.color, light.attenuation, surface);
    case TraceLight::Kind::spot:
        return sh::spotLight(light.position, light.direction, light.cosCutoff, light.spotExponent, light.color,
                             light.attenuation, surface);
    }
    return sh::directionalLight(light.direction, glm::vec3(0.0f));
}

// Sum over the visible lights, in scene order (as the shader's loop adds them).
sh::LightTerms directLight(const std::vector<TraceLight>& lights, const std::uint8_t* visible,
                           const scenes::Material& m, glm::vec3 position, glm::vec3 normal, glm::vec3 toEye) {
    sh::LightTerms total = sh::noLight();
    for (std::size_t i = 0; i < lights.size(); ++i) {
        if (visible && !visible[i]) continue;
        sh::LightSample light = sampleLight(lights[i], position);
        total = sh::addTerms(total, sh::blinnPhong(light, normal, toEye, m.diffuse, m.specular, m.shininess));
    }
    return total;
}

// The ambient layer: emission + ambient as the formula adds them with no light, as the
// rasterizer's shaders write it (limited to largestRadiance: two material colors near
// float's maximum add up to infinity).
glm::vec3 ambientLayer(const scenes::Material& m) {
    return sh::shadedColor(m.ambient, m.emission, sh::noLight());
}

// What a vertex shader (gouraud, flat) or fragment shader (phong) computes at one point.
Shade shadeAt(const std::vector<TraceLight>& lights, const std::uint8_t* visible, const scenes::Material& m,
              glm::vec3 position, glm::vec3 normal, glm::vec3 viewer) {
    glm::vec3 toEye = glm::normalize(viewer - position);
    sh::LightTerms terms = directLight(lights, visible, m, position, normal, toEye);
    Shade s;
    s.color = sh::shadedColor(m.ambient, m.emission, terms);
    s.ambient = ambientLayer(m);
    s.diffuse = terms.diffuse;
    s.specular = terms.specular;
    return s;
}

}  // namespace

Shade shade(const SurfacePoint& point, const std::vector<TraceLight>& lights, const std::uint8_t* visible,
            TraceShading mode) {
    const EyeObject& object = *point.object;
    const scenes::Material& m = object.material;
    if (object.ellipsoid || mode == TraceShading::phong || mode == TraceShading::exact) {
        return shadeAt(lights, visible, m, point.position, point.normal, point.viewer);
    }
    const glm::uvec3 tri = object.triangles[point.primID];
    if (mode == TraceShading::flat) {
        return shadeAt(lights, visible, m, object.positions[tri[2]], object.normals[tri[2]], point.viewer);
    }
    // gouraud: weights (1-u-v, u, v) on vertices 0, 1, 2.
    const float w[3] = {1.0f - point.u - point.v, point.u, point.v};
    Shade result;
    for (int k = 0; k < 3; ++k) {
        Shade vertex = shadeAt(lights, visible, m, object.positions[tri[k]], object.normals[tri[k]], point.viewer);
        result.diffuse += w[k] * vertex.diffuse;
        result.specular += w[k] * vertex.specular;
    }
    // Ambient and emission are one color per object: no interpolation to round it.
    result.ambient = ambientLayer(m);
    // The color is the sum of the interpolated parts, as GL's fragment shader adds them
    // (raster/shaders/surface.frag), not the interpolated sum: the formula limits each
    // sum to largestRadiance, which is not linear, so where a vertex's sum reaches the
    // limit, limiting before interpolating would differ from GL by up to the limit.
    sh::LightTerms parts;
    parts.diffuse = result.diffuse;
    parts.specular = result.specular;
    result.color = sh::shadedColor(result.ambient, glm::vec3(0.0f), parts);
    return result;
}

glm::vec3 limitRadiance(glm::vec3 radiance) {
    return sh::limitRadiance(radiance);
}

}  // namespace shadecheck::raytrace
