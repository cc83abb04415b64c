#include "raster/user_mutants.h"

#include <stdexcept>
#include <string>

#include "raster/glsl_sources.h"

namespace shadecheck::raster {
namespace {

// Each find text is the shortest that says what it changes (keep in sync with
// hw2_reference.frag). Which scene each needs to show: docs/SHADER_INTERFACES.md.
const std::vector<UserMutant> hw2Catalog = {
    {"emission-missing", "emission left out of the constant part",
     {{"vec4 result = emission + ambient;", "vec4 result = ambient;"}}},
    {"ambient-missing", "ambient left out of the constant part",
     {{"vec4 result = emission + ambient;", "vec4 result = emission;"}}},
    {"normal-not-transformed", "the object-space normal used as if it were in eye space",
     {{"normalize(transpose(inverse(mat3(modelview))) * mynormal)", "normalize(mynormal)"}}},
    {"normal-by-modelview", "the normal transformed by mat3(modelview), not its inverse transpose",
     {{"normalize(transpose(inverse(mat3(modelview))) * mynormal)", "normalize(mat3(modelview) * mynormal)"}}},
    {"normal-divided-by-w", "the normal transformed as a point, modelview * vec4(n, 1), and divided by w",
     {{"normalize(transpose(inverse(mat3(modelview))) * mynormal)",
       "normalize((modelview * vec4(mynormal, 1.0)).xyz / (modelview * vec4(mynormal, 1.0)).w)"}}},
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
    {"lights-beyond-numused", "the loop runs over all 10 slots: the unused ones are zero, normalize(0) is NaN",
     {{"i < numused;", "i < numLights;"}}},
    {"half-vector-not-normalized", "H = L + E used without normalizing",
     {{"vec3 halfvec = normalize(direction + eyedirn);", "vec3 halfvec = direction + eyedirn;"}}},
    // GLSL leaves an uninitialized local undefined: what the sum becomes is the driver's
    // (on llvmpipe its pixels change); the shader check's reading of the text (raster::
    // uninitializedReads) names it on any driver.
    {"accumulator-not-initialized", "the color sum declared without a value (undefined in GLSL) and added to",
     {{"vec4 result = emission + ambient;", "vec4 result;"},
      {"fragColor = result;", "fragColor = result + emission + ambient;"}}},
};

// Keep in sync with lecture_reference.frag. The lecture has no emission uniform: its
// ambient carries the formula's whole constant part (raster/user_pass.cpp).
const std::vector<UserMutant> lectureCatalog = {
    {"ambient-missing", "ambient left out of the sum",
     {{"fragColor = ambient + col0 + col1;", "fragColor = col0 + col1;"}}},
    {"light1-missing", "the point light (light1) left out of the sum",
     {{"fragColor = ambient + col0 + col1;", "fragColor = ambient + col0;"}}},
    {"direction-not-normalized", "light0's direction used at its length, not normalized",
     {{"vec3 direction0 = normalize(light0dirn);", "vec3 direction0 = light0dirn;"}}},
    {"point-light-as-directional", "light1's position used as a direction (the point not subtracted)",
     {{"normalize(position - mypos)", "normalize(position)"}}},
    {"eye-vector-reversed", "E from the eye to the point instead of from the point to the eye",
     {{"normalize(eyepos - mypos)", "normalize(mypos - eyepos)"}}},
    {"normal-not-renormalized", "the interpolated normal used without normalizing",
     {{"vec3 normal = normalize(mynormal);", "vec3 normal = mynormal;"}}},
    {"half-vector-not-normalized", "H = L + E used without normalizing",
     {{"vec3 half0 = normalize(direction0 + eyedirn);", "vec3 half0 = direction0 + eyedirn;"},
      {"vec3 half1 = normalize(direction1 + eyedirn);", "vec3 half1 = direction1 + eyedirn;"}}},
    {"specular-missing", "the specular term left out",
     {{"return lambert + phong;", "return lambert;"}}},
};

const EmbeddedSource& referenceFragment(ShaderInterface shaderInterface) {
    return shaderInterface == ShaderInterface::hw2 ? glsl::hw2ReferenceFragment : glsl::lectureReferenceFragment;
}

}  // namespace

std::span<const UserMutant> userMutants(ShaderInterface shaderInterface) {
    return shaderInterface == ShaderInterface::hw2 ? std::span<const UserMutant>(hw2Catalog)
                                                   : std::span<const UserMutant>(lectureCatalog);
}

UserProgram referenceProgram(ShaderInterface shaderInterface) {
    const EmbeddedSource& fragment = referenceFragment(shaderInterface);
    const EmbeddedSource& vertex = shaderInterface == ShaderInterface::hw2 ? glsl::hw2Vertex : glsl::lectureVertex;
    UserProgram program;
    program.fragment = {std::string(fragment.path), std::string(fragment.text)};
    program.vertex = {std::string(vertex.path), std::string(vertex.text)};
    program.shaderInterface = shaderInterface;
    program.interfaceChoice = "interface " + std::string(toString(shaderInterface)) + " (the reference's own)";
    return program;
}

UserProgram mutantProgram(ShaderInterface shaderInterface, const UserMutant& mutant) {
    UserProgram program = referenceProgram(shaderInterface);
    std::string& text = program.fragment.text;
    for (const auto& [find, replace] : mutant.edits) {
        std::size_t at = text.find(find);
        if (at == std::string::npos) {
            throw std::logic_error("user mutant '" + std::string(mutant.name) + "': '" + std::string(find) +
                                   "' does not occur in " + program.fragment.path);
        }
        for (; at != std::string::npos; at = text.find(find, at + replace.size())) text.replace(at, find.size(), replace);
    }
    program.fragment.path += " (" + std::string(mutant.name) + ")";
    program.uninitializedReads = locatedUninitializedReads(program.fragment);
    return program;
}

}  // namespace shadecheck::raster
