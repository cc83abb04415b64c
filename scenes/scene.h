// The parsed scene both engines consume: camera, eye-space lights, materials, objects.
#pragma once

#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "scenes/expect.h"
#include "scenes/mesh.h"
#include "scenes/scene_error.h"

namespace shadecheck::scenes {

enum class Dialect { hw2, hw3 };

// Camera as gluLookAt + gluPerspective: world-to-eye `view`, eye-to-clip `projection`
// (vertical fovy, aspect = width / height, depth range [zNear, zFar]).
struct Camera {
    glm::vec3 eye{0.0f};
    glm::vec3 center{0.0f, 0.0f, -1.0f};
    glm::vec3 up{0.0f, 1.0f, 0.0f};
    float fovyDegrees = 45.0f;
    float zNear = 0.1f;
    float zFar = 100.0f;
    glm::mat4 view{1.0f};
    glm::mat4 projection{1.0f};
};

enum class LightType { directional, point, spot };

// A light in eye space (the eye at the origin, looking down -z).
struct Light {
    LightType type = LightType::point;
    glm::vec3 position{0.0f};   // point and spot lights
    glm::vec3 direction{0.0f};  // unit; directional: towards the light; spot: along the beam
    // Directional and spot: the direction as declared, moved to eye space, not normalized; the
    // hw2 shader interface hands it on so (docs/SHADER_INTERFACES.md), as the course did.
    glm::vec3 declaredDirection{0.0f};
    glm::vec3 color{0.0f};
    glm::vec3 attenuation{1.0f, 0.0f, 0.0f};  // c0 c1 c2 of 1/(c0 + c1 d + c2 d^2)
    float spotCutoffDegrees = 180.0f;
    float spotExponent = 0.0f;
    SourceLocation location;

    bool isAttenuated() const { return attenuation != glm::vec3(1.0f, 0.0f, 0.0f); }
    // cos(cutoff), computed in double and rounded once, so that both engines test
    // against the same float (the shading formula takes the cosine, not the angle).
    float spotCosCutoff() const;
};

struct Material {
    glm::vec3 ambient{0.0f};
    glm::vec3 diffuse{0.0f};
    glm::vec3 specular{0.0f};
    glm::vec3 emission{0.0f};
    float shininess = 0.0f;

    bool operator==(const Material&) const = default;
};

enum class ShapeKind { triangles, sphere, cube, teapot, obj };

// An analytic sphere in object space; under a non-uniform model transform it is an
// ellipsoid. The tracer's `exact` mode intersects it instead of its tessellation.
struct AnalyticSphere {
    glm::vec3 center{0.0f};
    float radius = 1.0f;
};

// One object: a mesh in object space, the transform and material latched when it was
// read, and a stable id (declaration order, from 0).
struct Object {
    int id = 0;
    ShapeKind kind = ShapeKind::triangles;
    glm::mat4 model{1.0f};  // object to world
    Material material;
    Mesh mesh;
    std::optional<AnalyticSphere> sphere;
    // A `teapot size`: the tracer's `exact` mode traces its Bezier patches
    // (scenes/teapot_patches.h) at this size instead of its tessellation.
    std::optional<float> teapotSize;
    SourceLocation location;  // the line that declared it (the first, for a run of `tri`)
};

// A set of effects: those a scene calls for (SCENE_LANGUAGE.md, "Effects"), those an
// engine can show, those a trace simulates. Build one by name:
// `Effects{.attenuation = true, .spotLights = true}`.
struct Effects {
    bool attenuation = false;
    bool shadows = false;
    bool reflection = false;
    bool spotLights = false;

    static constexpr Effects all() {
        return {.attenuation = true, .shadows = true, .reflection = true, .spotLights = true};
    }
    // Those of this set that are also in `allowed`.
    constexpr Effects restrictedTo(const Effects& allowed) const {
        return {.attenuation = attenuation && allowed.attenuation,
                .shadows = shadows && allowed.shadows,
                .reflection = reflection && allowed.reflection,
                .spotLights = spotLights && allowed.spotLights};
    }
    // Those of this set that are not in `other`.
    constexpr Effects without(const Effects& other) const {
        return {.attenuation = attenuation && !other.attenuation,
                .shadows = shadows && !other.shadows,
                .reflection = reflection && !other.reflection,
                .spotLights = spotLights && !other.spotLights};
    }
    friend constexpr bool operator==(const Effects&, const Effects&) = default;
};

// How the dialect was decided, for `info` and for error messages.
enum class DialectSource { detected, defaulted, sceneCommand, commandLine };

struct Scene {
    std::string sourceName;  // the file it was read from
    Dialect dialect = Dialect::hw3;
    DialectSource dialectSource = DialectSource::defaulted;
    std::string dialectReason;  // e.g. "'light' at line 9"; empty when defaulted
    int width = 0;
    int height = 0;
    Camera camera;
    std::vector<Light> lights;
    std::vector<Object> objects;
    ShadingMode shading = ShadingMode::phong;  // the rasterizer's default mode
    int tessellationLevel = 0;
    int maxDepth = 5;  // hw3 recursion depth (1 = no reflection)
    Effects effects;
    std::string outputName;  // the `output` command's file name, if any
    std::vector<Expectation> expectations;

    std::size_t triangleCount() const;
    // Whether the tessellation level changes any mesh: the scene has a sphere or a
    // teapot (cubes, triangles and OBJ meshes are the same at every level).
    bool tessellationApplies() const;
    // The largest shininess of any object's material (0 for no objects).
    float maxShininess() const;
    // What the lit terms can add to one color channel: the largest over R, G, B of the
    // channel's largest diffuse or specular component of any material times the sum over
    // lights of the channel's light color (a red light on a blue material reaches
    // neither channel far), times 1/c0 for an attenuated light with c0 < 1 (the
    // attenuation's largest value, at d = 0). With c0 = 0 the attenuation has no
    // bound (it grows as 1/d or 1/d^2 towards the light) and the light counts with its
    // color alone. Precision budgets scale with it (shading/precision_budget.h).
    double lightingScale() const;
};

std::string_view toString(Dialect dialect);
std::string_view toString(DialectSource source);
std::string_view toString(LightType type);
std::string_view toString(ShapeKind kind);
// "attenuation,shadows,reflection,spot" for those on, "none" when none is: the words
// of the command line's --effects, also written to frame metadata.
std::string toString(const Effects& effects);

std::ostream& operator<<(std::ostream& out, const Light& light);
std::ostream& operator<<(std::ostream& out, const Object& object);
std::ostream& operator<<(std::ostream& out, const Scene& scene);

}  // namespace shadecheck::scenes
