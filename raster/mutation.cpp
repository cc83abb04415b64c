#include "raster/mutation.h"

#include <algorithm>
#include <stdexcept>

#include "raster/glsl_sources.h"

namespace shadecheck::raster {
namespace {

constexpr const char* formulas = "shading/blinn_phong.glsl";
constexpr const char* lighting = "raster/shaders/lighting.glsl";
constexpr const char* vertex = "raster/shaders/surface.vert";
constexpr const char* fragment = "raster/shaders/surface.frag";

// The fixed-function habit of a per-light ambient term: the sum of every light's color,
// defined before sumOfLights (lighting.glsl comes after the uniform blocks, before both
// stages' main), for the ambient-times-light-color mutant.
constexpr const char* sumOfLightColors = R"glsl(vec3 sumOfLightColors() {
    vec3 sum = vec3(0.0f);
#if DIRECTIONAL_LIGHTS > 0
    for (int i = 0; i < DIRECTIONAL_LIGHTS; ++i) sum += directionalLights[i].color;
#endif
#if POINT_LIGHTS > 0
    for (int i = 0; i < POINT_LIGHTS; ++i) sum += pointLights[i].color;
#endif
#if SPOT_LIGHTS > 0
    for (int i = 0; i < SPOT_LIGHTS; ++i) sum += spotLights[i].color;
#endif
    return sum;
}

LightTerms sumOfLights(vec3 position, vec3 normal) {)glsl";

Mutation edited(std::string name, std::string description, std::vector<SourceEdit> edits) {
    Mutation m;
    m.name = std::move(name);
    m.description = std::move(description);
    m.edits = std::move(edits);
    return m;
}

// The catalog, in pipeline order: vertex transform, lights, the formula's vectors, its
// terms, interpolation. Each find text is the shortest that says what it changes. The
// scene that kills each mutant is in docs/MUTATION.md.
std::vector<Mutation> makeCatalog() {
    std::vector<Mutation> all;
    all.push_back(edited("normal-by-modelview",
                         "normal transformed by the modelview's 3x3 instead of its inverse transpose",
                         {{vertex, "normalMatrix * objectNormal", "mat3(modelView) * objectNormal"}}));
    all.push_back(edited("normal-not-renormalized",
                         "interpolated normal used at its interpolated length, not renormalized per fragment",
                         {{fragment, "normalize(eyeNormal)", "eyeNormal"}}));
    {
        Mutation m;
        m.name = "normal-from-wrong-vertex";
        m.description = "each triangle corner gets the next corner's vertex normal (an unpacking slip)";
        m.rotateTriangleNormals = true;
        all.push_back(m);
    }
    // "Eye-space position not dehomogenized" is an equivalent mutant here: every scene
    // transform is affine, so modelView's bottom row is (0, 0, 0, 1) and w is exactly 1;
    // dividing by it (or not) changes no bit. The real bug next to it is shading at the
    // position after the projection, which is what the missing divide is a symptom of.
    all.push_back(edited("position-in-clip-space",
                         "shading point taken after the projection (clip space) instead of in eye space; "
                         "stands in for 'not dehomogenized', an equivalent mutant with affine transforms",
                         {{vertex, "eyePosition = position;", "position = gl_Position.xyz;\n    eyePosition = position;"}}));
    {
        Mutation m;
        m.name = "light-not-in-eye-space";
        m.description = "lights uploaded in world space (not moved by the view matrix) while shading in eye space";
        m.lightsInWorldSpace = true;
        all.push_back(m);
    }
    all.push_back(edited("directional-as-point",
                         "directional light's direction used as a position (w ignored)",
                         {{lighting, "directionalLight(directionalLights[i].direction,",
                           "pointLight(directionalLights[i].direction,"},
                          {lighting, "directionalLights[i].color);", "directionalLights[i].color, position);"}}));
    all.push_back(edited("eye-vector-reversed", "E points from the eye to the surface instead of towards the eye",
                         {{lighting, "normalize(-position)", "normalize(position)"}}));
    all.push_back(edited("infinite-viewer",
                         "E fixed to +z (GL's non-local viewer) where the formula has the true eye direction",
                         {{lighting, "normalize(-position)", "vec3(0.0f, 0.0f, 1.0f)"}}));
    all.push_back(edited("ndotl-not-clamped", "N.L not clamped at 0: back-facing light subtracts",
                         {{formulas, "max(dot(normal, light.toLight), 0.0f)", "dot(normal, light.toLight)"}}));
    // The shared formula deliberately does not gate the specular term on N.L > 0 (the
    // lecture's shader does not); the classic disagreement is the other convention.
    all.push_back(edited("specular-gated-on-lit-side",
                         "specular gated on N.L > 0, against the formula's ungated lecture convention",
                         {{formulas, "specularLobe(dot(normal, halfVector), shininess)",
                           "specularLobe(dot(normal, halfVector), shininess) * float(dot(normal, light.toLight) > 0.0f)"}}));
    all.push_back(edited("half-vector-not-normalized", "H = L + E used without normalizing it",
                         {{formulas, "normalize(halfSum)", "halfSum"}}));
    all.push_back(edited("phong-for-blinn", "Phong's R.E used where Blinn's N.H is meant",
                         {{formulas, "dot(normal, halfVector)", "dot(reflect(-light.toLight, normal), toEye)"}}));
    all.push_back(edited("shininess-off-by-one", "specular exponent shininess + 1",
                         {{lighting, "materialSpecular, shininess)", "materialSpecular, shininess + 1.0f)"}}));
    all.push_back(edited("ambient-times-light-color",
                         "ambient multiplied by the lights' color (a per-light ambient) instead of added once",
                         {{lighting, "LightTerms sumOfLights(vec3 position, vec3 normal) {", sumOfLightColors},
                          {vertex, "shadedColor(materialAmbient,", "shadedColor(materialAmbient * sumOfLightColors(),"},
                          {fragment, "shadedColor(materialAmbient,", "shadedColor(materialAmbient * sumOfLightColors(),"}}));
    all.push_back(edited("linear-attenuation", "attenuation's c2 term multiplied by d instead of d^2",
                         {{formulas, "coefficients.z * lightDistance * lightDistance", "coefficients.z * lightDistance"}}));
    all.push_back(edited("spot-direction-reversed", "spot cosine taken with L instead of -L (the cone points backwards)",
                         {{formulas, "dot(-toLight, spotDirection)", "dot(toLight, spotDirection)"}}));
    all.push_back(edited("lights-overwritten", "each light's terms replace the running sum instead of adding to it",
                         {{formulas, "return addTerms(total, ", "return ("}}));
    {
        Mutation m;
        m.name = "provoking-vertex-first";
        m.description = "flat mode takes the first vertex's color, where GL's default and the tracer take the last";
        m.firstProvokingVertex = true;
        all.push_back(m);
    }
    // Screen-linear (affine) interpolation of Gouraud's vertex results, the early
    // rasterizers' shortcut. Written with GL's own perspective-correct interpolation
    // rather than the `noperspective` qualifier: interpolating v w perspective-correctly
    // gives (sum b_i v_i) / (sum b_i / w_i), and gl_FragCoord.w is sum b_i / w_i, so the
    // product is sum b_i v_i, linear in the screen barycentrics b_i. (llvmpipe's
    // noperspective path gave non-finite values on triangles the frustum clips, Mesa
    // 22.3.6: a driver quirk, not the bug this mutant is about.) Gouraud only: flat and
    // Phong keep their interpolation.
    all.push_back(edited("screen-space-interpolation",
                         "Gouraud's vertex colors interpolated linearly in screen space, not perspective-correct",
                         {{vertex, "vertexDiffuse = total.diffuse;",
                           "vertexDiffuse = total.diffuse * (SHADING_GOURAUD == 1 ? gl_Position.w : 1.0f);"},
                          {vertex, "vertexSpecular = total.specular;",
                           "vertexSpecular = total.specular * (SHADING_GOURAUD == 1 ? gl_Position.w : 1.0f);"},
                          {fragment, "total.diffuse = vertexDiffuse;",
                           "total.diffuse = vertexDiffuse * (SHADING_GOURAUD == 1 ? gl_FragCoord.w : 1.0f);"},
                          {fragment, "total.specular = vertexSpecular;",
                           "total.specular = vertexSpecular * (SHADING_GOURAUD == 1 ? gl_FragCoord.w : 1.0f);"}}));
    return all;
}

// The pieces of the surface programs (raster/shader_source.cpp, surfaceSources): the
// only text a mutant may edit.
constexpr EmbeddedSource surfacePieces[] = {glsl::blinnPhong, glsl::uniforms,      glsl::lighting,
                                            glsl::interface,  glsl::surfaceVertex, glsl::surfaceFragment};

}  // namespace

std::span<const Mutation> shadingMutants() {
    static const std::vector<Mutation> catalog = makeCatalog();
    return catalog;
}

const Mutation* findMutant(std::string_view name) {
    for (const Mutation& m : shadingMutants()) {
        if (m.name == name) return &m;
    }
    return nullptr;
}

std::string applyEdits(const Mutation& mutation, std::string_view file, std::string_view text) {
    std::string result(text);
    for (const SourceEdit& edit : mutation.edits) {
        if (edit.file != file) continue;
        if (edit.find.empty()) {
            throw std::logic_error("mutant " + mutation.name + ": an edit of " + edit.file + " has no text to find");
        }
        std::size_t count = 0;
        for (std::size_t at = result.find(edit.find); at != std::string::npos;
             at = result.find(edit.find, at + edit.replace.size())) {
            result.replace(at, edit.find.size(), edit.replace);
            ++count;
        }
        if (count == 0) {
            throw std::logic_error("mutant " + mutation.name + ": '" + edit.find + "' does not occur in " +
                                   edit.file + " (the file changed: update the mutant)");
        }
    }
    return result;
}

void checkEdits(const Mutation& mutation) {
    for (const SourceEdit& edit : mutation.edits) {
        const auto* piece = std::find_if(std::begin(surfacePieces), std::end(surfacePieces),
                                         [&](const EmbeddedSource& p) { return p.path == edit.file; });
        if (piece == std::end(surfacePieces)) {
            throw std::logic_error("mutant " + mutation.name + ": " + edit.file +
                                   " is not a piece of the surface programs");
        }
    }
    for (const EmbeddedSource& piece : surfacePieces) applyEdits(mutation, piece.path, piece.text);
}

}  // namespace shadecheck::raster
