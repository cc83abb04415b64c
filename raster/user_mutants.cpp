#include "raster/user_mutants.h"

#include <stdexcept>
#include <string>

#include "raster/glsl_sources.h"

namespace shadecheck::raster {
namespace {

// Each find text is the shortest that says what it changes (keep in sync with
// hw2_reference.frag). Bugs that need a scene to show: docs/SHADER_INTERFACES.md.
const std::vector<UserMutant> hw2Catalog = {
    {"emission-missing", "emission left out of the constant part",
     {{"vec4 result = emission + ambient;", "vec4 result = ambient;"}}},
    {"ambient-missing", "ambient left out of the constant part",
     {{"vec4 result = emission + ambient;", "vec4 result = emission;"}}},
    {"normal-not-transformed", "the object-space normal used as if it were in eye space",
     {{"normalize(transpose(inverse(mat3(modelview))) * mynormal)", "normalize(mynormal)"}}},
    {"normal-by-modelview", "the normal transformed by mat3(modelview), not its inverse transpose",
     {{"normalize(transpose(inverse(mat3(modelview))) * mynormal)", "normalize(mat3(modelview) * mynormal)"}}},
    {"object-space-shading", "the point left in object space (not transformed by modelview)",
     {{"vec4 p = modelview * myvertex;", "vec4 p = myvertex;"}}},
    {"direction-not-normalized", "a directional light's direction used at its length, not normalized",
     {{"direction = normalize(lightposn[i].xyz);", "direction = lightposn[i].xyz;"}}},
    {"all-lights-point", "every light treated as a point light (w ignored)",
     {{"if (lightposn[i].w == 0.0) {", "if (false) {"}}},
    {"all-lights-directional", "every light treated as a directional light",
     {{"if (lightposn[i].w == 0.0) {", "if (true) {"}}},
    {"light-count-off-by-one", "the loop stops one light early",
     {{"i < numused;", "i < numused - 1;"}}},
    {"half-vector-not-normalized", "H = L + E used without normalizing",
     {{"vec3 halfvec = normalize(direction + eyedirn);", "vec3 halfvec = direction + eyedirn;"}}},
};

}  // namespace

std::span<const UserMutant> userMutants(ShaderInterface shaderInterface) {
    if (shaderInterface == ShaderInterface::hw2) return hw2Catalog;
    return {};
}

UserProgram mutantProgram(const UserMutant& mutant) {
    std::string text(glsl::hw2ReferenceFragment.text);
    for (const auto& [find, replace] : mutant.edits) {
        std::size_t at = text.find(find);
        if (at == std::string::npos) {
            throw std::logic_error("user mutant '" + std::string(mutant.name) + "': '" + std::string(find) +
                                   "' does not occur in " + std::string(glsl::hw2ReferenceFragment.path));
        }
        for (; at != std::string::npos; at = text.find(find, at + replace.size())) text.replace(at, find.size(), replace);
    }
    UserProgram program;
    program.fragment = {std::string(glsl::hw2ReferenceFragment.path) + " (" + std::string(mutant.name) + ")", text};
    program.vertex = {std::string(glsl::hw2Vertex.path), std::string(glsl::hw2Vertex.text)};
    program.shaderInterface = ShaderInterface::hw2;
    return program;
}

}  // namespace shadecheck::raster
