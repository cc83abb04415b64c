// A user's GLSL program (`verify --shader`) and the course interface that feeds it.
#pragma once

#include <optional>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "scenes/scene.h"

namespace shadecheck::raster {

// The uniforms, attributes and outputs a user's program is fed through; each uniform's
// type, meaning and coordinate space: docs/SHADER_INTERFACES.md.
enum class ShaderInterface { hw2, lecture };
std::string_view toString(ShaderInterface shaderInterface);
std::optional<ShaderInterface> parseShaderInterface(std::string_view word);

// The lights the hw2 interface has slots for (the course's numLights).
inline constexpr int hw2LightSlots = 10;

// One uniform an interface defines; `color` may be vec3 or vec4 (vec3Or4).
enum class UniformType { intType, boolType, floatType, vec3, vec4, vec3Or4, mat3, mat4 };
struct InterfaceUniform {
    std::string_view name;
    UniformType type;
    int count = 1;  // array length
};
// Every uniform of the interface, its vertex shader's included (docs/SHADER_INTERFACES.md).
std::span<const InterfaceUniform> interfaceUniforms(ShaderInterface shaderInterface);

// A mistake in the user's program, located in the user's file: a compile error
// ("light.frag.glsl:12:5: error: ..." with the driver's message), a link error, a
// profile the core context cannot run, or a uniform of the wrong type. One line per
// problem; the command prints what() and exits 4.
class UserShaderError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

struct UserShaderFile {
    std::string path;  // as given, for messages
    std::string text;
};

struct UserProgram {
    UserShaderFile fragment;
    UserShaderFile vertex;  // the user's, or the interface's own (raster/shaders/hw2.vert, lecture.vert)
    bool ownVertex = false;  // vertex is the user's
    ShaderInterface shaderInterface = ShaderInterface::hw2;
    std::string interfaceChoice;  // one line: which interface and why ("detected from ...")
    // Uniforms the program declares that the interface does not define, by name: a
    // renamed interface uniform is a likely bug (it stays zero).
    std::vector<std::string> undefinedUniforms;
    // Locals read before they are written, in either stage of the user's own files
    // (uninitializedReads), as "path:line:column: 'result' ...".
    std::vector<std::string> uninitializedReads;
};

// Reads the files and picks the interface: `forced`, or detected from the uniforms the
// program declares. Throws UserShaderError for a program written for GLSL 1.20's
// fixed-function state (gl_ModelViewMatrix, gl_NormalMatrix, gl_FragColor, no
// #version): the context is core (GLSL 3.30), and the message says what to change.
// Throws image::FileError for a file that cannot be read.
UserProgram loadUserProgram(const std::string& fragmentPath, const std::string& vertexPath,
                            std::optional<ShaderInterface> forced);

// The uniform names a GLSL text declares (comments skipped), in order.
std::vector<std::string> declaredUniforms(std::string_view text);

// A local variable declared without a value whose first use reads it: `vec4 result;`
// then `result += ...` (GLSL leaves its value undefined: some drivers start it at 0,
// others leave garbage). Only sure reads count: a compound assignment or ++/--, the
// right side of an assignment, a return; a first use as a call's argument (which may
// be an `out` parameter) or a write (`result = `, `result.x = `) does not.
struct UninitializedRead {
    std::string name;
    int line = 0;    // of the read, 1-based
    int column = 0;  // 1-based
    int declaredLine = 0;
};
std::vector<UninitializedRead> uninitializedReads(std::string_view text);
// The same as one line each: "path:line:column: 'result' is read before it is written
// (declared at line N without a value)".
std::vector<std::string> locatedUninitializedReads(const UserShaderFile& file);

// Why the interface cannot express this scene (hw2: spot lights, attenuation, more
// than 10 lights; lecture: more than one directional or point light, spot lights,
// attenuation), one line naming the scene line; empty when it can.
std::string interfaceRefusal(ShaderInterface shaderInterface, const scenes::Scene& scene);

// The driver's compile log with each "0:LINE(COLUMN): message" line rewritten as
// "PATH:LINE:COLUMN: message" (the user's text is compiled as it is, so the driver's
// line is the file's line); other lines kept, indented.
std::string locateDriverLog(const std::string& log, const std::string& path);

}  // namespace shadecheck::raster
