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
        return sh::unattenuatedSpotLight(light.position, light.direction, light.cosCutoff, light.spotExponent,
                                         light.color, surface);
    case TraceLight::Kind::attenuatedSpot:
        return sh::spotLight(light.position, light.direction, light.cosCutoff, light.spotExponent, light.color,
                             light.attenuation, surface);
    }
    return sh::directionalLight(light.direction, glm::vec3(0.0f));
}

// Sum over the visible lights in the order prepareLights gave them, which is the
// shader's: directional, point, spot, each kind in scene order (scenes/light_order.h).
sh::LightTerms directLight(const std::vector<TraceLight>& lights, const std::uint8_t* visible,
                           const scenes::Material& m, glm::vec3 position, glm::vec3 normal, glm::vec3 toEye) {
    sh::LightTerms total = sh::noLight();
    for (std::size_t i = 0; i < lights.size(); ++i) {
        if (visible && !visible[i]) continue;
        total = sh::addLight(total, sampleLight(lights[i], position), normal, toEye, m.diffuse, m.specular,
                             m.shininess);
    }
    return total;
}

// The ambient layer: emission + ambient as the formula adds them with no light, as the
// rasterizer's shaders write it (limited to largestRadiance: two material colors near
// float's maximum add up to infinity).
glm::vec3 ambientLayer(glm::vec3 ambient, glm::vec3 emission) {
    return sh::shadedColor(ambient, emission, sh::noLight());
}

// The shade of a point from its light's sums: what the fragment shader writes (flat:
// the provoking vertex's sums).
Shade shadeFromTerms(glm::vec3 ambient, glm::vec3 emission, const sh::LightTerms& terms) {
    Shade s;
    s.color = sh::shadedColor(ambient, emission, terms);
    s.ambient = ambientLayer(ambient, emission);
    s.diffuse = terms.diffuse;
    s.specular = terms.specular;
    return s;
}

// The light's sums at one point: what a vertex shader (gouraud, flat) or fragment
// shader (phong) computes there.
sh::LightTerms lightAt(const std::vector<TraceLight>& lights, const std::uint8_t* visible, const scenes::Material& m,
                       glm::vec3 position, glm::vec3 normal, glm::vec3 viewer) {
    return directLight(lights, visible, m, position, normal, glm::normalize(viewer - position));
}

LightParts partsOf(const sh::LightTerms& terms) {
    LightParts parts;
    parts.diffuse = terms.diffuse;
    parts.specular = terms.specular;
    return parts;
}

sh::LightTerms termsOf(const LightParts& parts) {
    sh::LightTerms terms;
    terms.diffuse = parts.diffuse;
    terms.specular = parts.specular;
    return terms;
}

// gouraud: the vertices' light weighed (1-u-v, u, v) on vertices 0, 1, 2.
Shade gouraudFromVertices(glm::vec3 ambient, glm::vec3 emission, float u, float v, const LightParts corners[3]) {
    const float w[3] = {1.0f - u - v, u, v};
    Shade result;
    for (int k = 0; k < 3; ++k) {
        result.diffuse += w[k] * corners[k].diffuse;
        result.specular += w[k] * corners[k].specular;
    }
    // Ambient and emission are one color per object: no interpolation to round it.
    result.ambient = ambientLayer(ambient, emission);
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

// A gouraud or flat hit's shade from its triangle's vertices' light, corners[k] at
// vertex k: shade()'s last step, and shadePacketFromVertices' for each lane.
Shade shadeFromVertices(const scenes::Material& m, TraceShading mode, float u, float v, const LightParts corners[3]) {
    return mode == TraceShading::flat ? shadeFromTerms(m.ambient, m.emission, termsOf(corners[2]))
                                      : gouraudFromVertices(m.ambient, m.emission, u, v, corners);
}

// ---------------------------------------------------------------------------------
// A packet's lanes as structures of arrays: GCC vectorizes a loop over the lanes whose
// body is the formula (inlined, straight-line: shading/blinn_phong.glsl's rules) when
// this file is compiled with -fno-trapping-math -fno-math-errno (raytrace/
// CMakeLists.txt): the first lets it evaluate both sides of a selection, the second
// lets sqrt be an instruction instead of a call. Neither changes a value, and every
// lane computes the same operations in the same order as the scalar code above.

// What the formula needs at each lane besides SurfacePacket's position and normal.
struct PacketInputs {
    LaneVectors toEye, ambient, emission, diffuse, specular;
    alignas(64) float shininess[packetLanes];
};

struct PacketSums {
    LaneVectors diffuse, specular;
};

// after = before plus one light's terms at the lanes it reaches (those in shadow keep
// their sums), as directLight adds them: the light kind is fixed per call, so the loop
// has no switch. Two buffers, not one updated in place: GCC turns a store of either
// the new or the old value into a conditional store, which it will not vectorize.
// flatten: the formula's functions must be inlined into the loop for it to vectorize.
template <TraceLight::Kind kind>
[[gnu::flatten]] void addLightToPacket(const TraceLight& light, const SurfacePacket& points, const PacketInputs& in,
                                       const LaneMask& reaches,
                                       const PacketSums& before, PacketSums& after) {
    // The same for every point (and computed outside the loop: copied in from the
    // light inside it, the sample kept the loop from vectorizing).
    const sh::LightSample directional = sh::directionalLight(light.direction, light.color);
    for (int i = 0; i < packetLanes; ++i) {
        const glm::vec3 position = points.position.at(i);
        sh::LightSample sample;
        if constexpr (kind == TraceLight::Kind::directional) {
            sample = directional;
        } else if constexpr (kind == TraceLight::Kind::point) {
            sample = sh::pointLight(light.position, light.color, position);
        } else if constexpr (kind == TraceLight::Kind::attenuatedPoint) {
            sample = sh::attenuatedPointLight(light.position, light.color, light.attenuation, position);
        } else if constexpr (kind == TraceLight::Kind::spot) {
            sample = sh::unattenuatedSpotLight(light.position, light.direction, light.cosCutoff, light.spotExponent,
                                               light.color, position);
        } else {
            sample = sh::spotLight(light.position, light.direction, light.cosCutoff, light.spotExponent,
                                   light.color, light.attenuation, position);
        }
        sh::LightTerms total;
        total.diffuse = before.diffuse.at(i);
        total.specular = before.specular.at(i);
        const sh::LightTerms added = sh::addLight(total, sample, points.normal.at(i), in.toEye.at(i),
                                                  in.diffuse.at(i), in.specular.at(i), in.shininess[i]);
        const bool reached = reaches.on[i] != 0;
        after.diffuse.set(i, select(reached, added.diffuse, total.diffuse));
        after.specular.set(i, select(reached, added.specular, total.specular));
    }
}

}  // namespace

bool shadesAtHit(const EyeObject& object, TraceShading mode) {
    return object.ellipsoid || mode == TraceShading::phong || mode == TraceShading::exact;
}

// Compiled three times, for AVX-512, AVX2 and baseline x86-64 (SSE2), and picked at
// load time for the machine: wider vectors take more lanes per instruction, and every
// lane computes the same IEEE operations whichever is picked (no FMA: contraction is
// off), so the three give the same bits (SHADECHECK_LANE_CLONES, lanes.h).
SHADECHECK_LANE_CLONES [[gnu::flatten]]
void shadePacketAtHits(const SurfacePacket& points, const std::vector<TraceLight>& lights,
                       const std::uint8_t* visibility, ShadePacket& out) {
    PacketInputs in;
    PacketSums sums[2];  // the sums before and after each light, in turn
    static const scenes::Material noMaterial;
    for (int i = 0; i < packetLanes; ++i) {
        // A lane without a hit computes on SurfacePacket's harmless point, and its
        // result is dropped: with the material of the packet's one object where it has
        // one (the usual case, and then no lane needs a load of its own), else none. (The
        // material is chosen by pointer: a conditional copy would be a branch per lane.)
        const EyeObject* object = points.sole ? points.sole : points.object[i];
        const scenes::Material& m = *(object ? &object->material : &noMaterial);
        in.ambient.set(i, m.ambient);
        in.emission.set(i, m.emission);
        in.diffuse.set(i, m.diffuse);
        in.specular.set(i, m.specular);
        in.shininess[i] = m.shininess;
        sums[0].diffuse.set(i, sh::noLight().diffuse);
        sums[0].specular.set(i, sh::noLight().specular);
    }
    for (int i = 0; i < packetLanes; ++i) {
        in.toEye.set(i, glm::normalize(points.viewer.at(i) - points.position.at(i)));
    }

    LaneMask reaches;
    int current = 0;
    for (std::size_t l = 0; l < lights.size(); ++l) {
        for (int i = 0; i < packetLanes; ++i) {
            reaches.on[i] = visibility ? visibility[static_cast<std::size_t>(i) * lights.size() + l] : 1;
        }
        const PacketSums& before = sums[current];
        PacketSums& after = sums[1 - current];
        using Kind = TraceLight::Kind;
        const TraceLight& light = lights[l];
        switch (light.kind) {
        case Kind::directional: addLightToPacket<Kind::directional>(light, points, in, reaches, before, after); break;
        case Kind::point: addLightToPacket<Kind::point>(light, points, in, reaches, before, after); break;
        case Kind::attenuatedPoint:
            addLightToPacket<Kind::attenuatedPoint>(light, points, in, reaches, before, after);
            break;
        case Kind::spot: addLightToPacket<Kind::spot>(light, points, in, reaches, before, after); break;
        case Kind::attenuatedSpot:
            addLightToPacket<Kind::attenuatedSpot>(light, points, in, reaches, before, after);
            break;
        }
        current = 1 - current;
    }

    const PacketSums& total = sums[current];
    for (int i = 0; i < packetLanes; ++i) {
        sh::LightTerms terms;
        terms.diffuse = total.diffuse.at(i);
        terms.specular = total.specular.at(i);
        out.color.set(i, sh::shadedColor(in.ambient.at(i), in.emission.at(i), terms));
        out.ambient.set(i, sh::shadedColor(in.ambient.at(i), in.emission.at(i), sh::noLight()));
        out.diffuse.set(i, terms.diffuse);
        out.specular.set(i, terms.specular);
    }
}

void ShadePacket::set(int i, const Shade& shade) {
    color.set(i, shade.color);
    ambient.set(i, shade.ambient);
    diffuse.set(i, shade.diffuse);
    specular.set(i, shade.specular);
}

void shadeVertex(const std::vector<TraceLight>& lights, bool perLight, const scenes::Material& m,
                 glm::vec3 position, glm::vec3 normal, glm::vec3 viewer, LightParts* slots) {
    if (!perLight) {
        slots[0] = partsOf(lightAt(lights, nullptr, m, position, normal, viewer));
        return;
    }
    // addLight(noLight, l) is addTerms(noLight, blinnPhong(l)): this light's term as
    // directLight would add it, kept apart for sumVisible to add.
    const glm::vec3 toEye = glm::normalize(viewer - position);
    for (std::size_t l = 0; l < lights.size(); ++l) {
        slots[l] = partsOf(sh::blinnPhong(sampleLight(lights[l], position), normal, toEye, m.diffuse, m.specular,
                                          m.shininess));
    }
}

LightParts sumVisible(const LightParts* perLight, std::size_t count, const std::uint8_t* visible) {
    // directLight's loop, with each light's blinnPhong already computed.
    sh::LightTerms total = sh::noLight();
    for (std::size_t l = 0; l < count; ++l) {
        if (visible && !visible[l]) continue;
        total = sh::addTerms(total, termsOf(perLight[l]));
    }
    return partsOf(total);
}

// Compiled three times, as shadePacketAtHits; each lane calls what shadeFromVertices
// calls, shadeFromTerms or gouraudFromVertices, so the bits are the same.
SHADECHECK_LANE_CLONES [[gnu::flatten]]
void shadePacketFromVertices(const SurfacePacket& points, TraceShading mode, const VertexLightPacket& corners,
                             ShadePacket& out) {
    static const scenes::Material noMaterial;
    LaneVectors ambient, emission;
    for (int i = 0; i < packetLanes; ++i) {
        // As in shadePacketAtHits: a material by pointer, none where no lane hit.
        const EyeObject* object = points.sole ? points.sole : points.object[i];
        const scenes::Material& m = *(object ? &object->material : &noMaterial);
        ambient.set(i, m.ambient);
        emission.set(i, m.emission);
    }
    // Two loops, not one with the mode inside: each is straight-line code.
    if (mode == TraceShading::flat) {
        for (int i = 0; i < packetLanes; ++i) {
            sh::LightTerms provoking;
            provoking.diffuse = corners.diffuse[2].at(i);
            provoking.specular = corners.specular[2].at(i);
            out.set(i, shadeFromTerms(ambient.at(i), emission.at(i), provoking));
        }
    } else {
        for (int i = 0; i < packetLanes; ++i) {
            LightParts c[3];
            for (int k = 0; k < 3; ++k) {
                c[k].diffuse = corners.diffuse[k].at(i);
                c[k].specular = corners.specular[k].at(i);
            }
            out.set(i, gouraudFromVertices(ambient.at(i), emission.at(i), points.u[i], points.v[i], c));
        }
    }
}

Shade shade(const SurfacePoint& point, const std::vector<TraceLight>& lights, const std::uint8_t* visible,
            TraceShading mode) {
    const EyeObject& object = *point.object;
    const scenes::Material& m = object.material;
    if (shadesAtHit(object, mode)) {
        return shadeFromTerms(m.ambient, m.emission,
                              lightAt(lights, visible, m, point.position, point.normal, point.viewer));
    }
    // The formula at each vertex the mode reads (flat: the provoking one only).
    const glm::uvec3 tri = object.triangles[point.primID];
    LightParts corners[3];
    for (int k = mode == TraceShading::flat ? 2 : 0; k < 3; ++k) {
        corners[k] = partsOf(lightAt(lights, visible, m, object.positions[tri[k]], object.normals[tri[k]],
                                     point.viewer));
    }
    return shadeFromVertices(m, mode, point.u, point.v, corners);
}

glm::vec3 limitRadiance(glm::vec3 radiance) {
    return sh::limitRadiance(radiance);
}

}  // namespace shadecheck::raytrace
