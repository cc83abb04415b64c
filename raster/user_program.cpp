#include "raster/user_program.h"

#include <algorithm>
#include <array>
#include <fstream>
#include <regex>
#include <sstream>

#include "image/image_error.h"
#include "raster/glsl_sources.h"

namespace shadecheck::raster {
namespace {

using U = UniformType;

// Keep in sync: docs/SHADER_INTERFACES.md (the contract) and raster/user_pass.cpp (the
// values). The vertex shaders' uniforms are part of the interface: a user's own vertex
// shader may use them.
constexpr std::array<InterfaceUniform, 12> hw2Uniforms = {{
    {"modelview", U::mat4},      {"projection", U::mat4},   {"lightposn", U::vec4, hw2LightSlots},
    {"lightcolor", U::vec4, hw2LightSlots},                 {"numused", U::intType},
    {"enablelighting", U::boolType},                        {"ambient", U::vec4},
    {"diffuse", U::vec4},        {"specular", U::vec4},     {"emission", U::vec4},
    {"shininess", U::floatType}, {"color", U::vec3Or4},
}};
constexpr std::array<InterfaceUniform, 14> lectureUniforms = {{
    {"modelview", U::mat4},     {"projection", U::mat4},   {"normalmatrix", U::mat3},
    {"light0dirn", U::vec3},    {"light0color", U::vec4},  {"light1posn", U::vec4},
    {"light1color", U::vec4},   {"ambient", U::vec4},      {"diffuse", U::vec4},
    {"specular", U::vec4},      {"shininess", U::floatType}, {"islight", U::intType},
    {"istex", U::intType},      {"color", U::vec3Or4},
}};

// The uniforms only one interface has: what detection counts.
constexpr std::array<std::string_view, 5> hw2Marks = {"lightposn", "lightcolor", "numused", "enablelighting", "emission"};
constexpr std::array<std::string_view, 4> lectureMarks = {"light0dirn", "light0color", "light1posn", "light1color"};

std::string readText(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw image::FileError(path, "cannot open the shader file");
    std::ostringstream text;
    text << in.rdbuf();
    if (in.bad()) throw image::FileError(path, "cannot read the shader file");
    return text.str();
}

// The text with comments blanked (newlines kept, so line numbers stay).
std::string withoutComments(std::string_view text) {
    std::string out(text);
    for (std::size_t i = 0; i + 1 < out.size(); ++i) {
        if (out[i] == '/' && out[i + 1] == '/') {
            while (i < out.size() && out[i] != '\n') out[i++] = ' ';
        } else if (out[i] == '/' && out[i + 1] == '*') {
            const std::size_t end = out.find("*/", i + 2);
            const std::size_t stop = end == std::string::npos ? out.size() : end + 2;
            for (; i < stop; ++i) if (out[i] != '\n') out[i] = ' ';
        }
    }
    return out;
}

int lineOf(std::string_view text, std::size_t offset) {
    return 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(offset), '\n'));
}

// GLSL 1.20's fixed-function names, and what a core program writes instead.
struct FixedFunctionName {
    std::string_view name;
    std::string_view instead;
};
constexpr std::array<FixedFunctionName, 9> fixedFunction = {{
    {"gl_ModelViewProjectionMatrix", "projection * modelview"},
    {"gl_ModelViewMatrixInverseTranspose", "transpose(inverse(modelview))"},
    {"gl_ModelViewMatrix", "uniform mat4 modelview"},
    {"gl_ProjectionMatrix", "uniform mat4 projection"},
    {"gl_NormalMatrix", "transpose(inverse(mat3(modelview)))"},
    {"gl_FragColor", "out vec4 fragColor"},
    {"gl_Vertex", "in vec3 position (location 0)"},
    {"gl_Normal", "in vec3 normal (location 1)"},
    {"ftransform", "projection * modelview * vec4(position, 1.0)"},
}};

// Refuses a program a core context cannot run, in one line saying why and what to change.
void checkCoreProfile(const UserShaderFile& file) {
    const std::string text = withoutComments(file.text);
    static const std::regex versionLine(R"(#[ \t]*version[ \t]+(\d+)([ \t]+(\w+))?)");
    std::smatch version;
    const bool hasVersion = std::regex_search(text, version, versionLine);
    const int number = hasVersion ? std::stoi(version[1].str()) : 110;
    const bool compatibility = hasVersion && version[3].str() == "compatibility";
    std::string uses;
    std::string instead;
    int firstLine = 0;
    for (const FixedFunctionName& f : fixedFunction) {
        static const std::string word = R"(\b)";
        std::smatch found;
        const std::string target(f.name);
        if (!std::regex_search(text, found, std::regex(word + target + word))) continue;
        const int line = lineOf(text, static_cast<std::size_t>(found.position(0)));
        if (firstLine == 0 || line < firstLine) firstLine = line;
        uses += (uses.empty() ? "" : ", ") + target;
        instead += (instead.empty() ? "" : "; ") + target + " -> " + std::string(f.instead);
    }
    if (number >= 330 && !compatibility && uses.empty()) return;
    const std::string where = file.path + ":" + std::to_string(firstLine ? firstLine : (hasVersion ? lineOf(text, static_cast<std::size_t>(version.position(0))) : 1));
    std::string what = hasVersion ? "#version " + version[1].str() + (compatibility ? " compatibility" : "") : "no #version (GLSL 1.10)";
    if (!uses.empty()) what += " using " + uses;
    throw UserShaderError(where + ": " + what +
                          ": shadecheck runs a core context (GLSL 3.30) without fixed-function state; write "
                          "#version 330 core and use the interface (docs/SHADER_INTERFACES.md)" +
                          (instead.empty() ? std::string() : ": " + instead));
}

bool declares(const std::vector<std::string>& names, std::string_view name) {
    return std::find(names.begin(), names.end(), name) != names.end();
}

}  // namespace

std::string_view toString(ShaderInterface shaderInterface) {
    return shaderInterface == ShaderInterface::hw2 ? "hw2" : "lecture";
}

std::optional<ShaderInterface> parseShaderInterface(std::string_view word) {
    if (word == "hw2") return ShaderInterface::hw2;
    if (word == "lecture") return ShaderInterface::lecture;
    return std::nullopt;
}

std::span<const InterfaceUniform> interfaceUniforms(ShaderInterface shaderInterface) {
    if (shaderInterface == ShaderInterface::hw2) return hw2Uniforms;
    return lectureUniforms;
}

std::vector<std::string> declaredUniforms(std::string_view text) {
    const std::string code = withoutComments(text);
    // "uniform [precision] TYPE a, b[10] = ...;" (no uniform blocks in either interface).
    static const std::regex declaration(R"(\buniform\s+(?:(?:lowp|mediump|highp)\s+)?\w+\s+([^;{]+);)");
    static const std::regex name(R"(^\s*(\w+))");
    std::vector<std::string> names;
    for (auto it = std::sregex_iterator(code.begin(), code.end(), declaration); it != std::sregex_iterator(); ++it) {
        std::stringstream list((*it)[1].str());
        std::string part;
        while (std::getline(list, part, ',')) {
            std::smatch m;
            if (std::regex_search(part, m, name) && !declares(names, m[1].str())) names.push_back(m[1].str());
        }
    }
    return names;
}

UserProgram loadUserProgram(const std::string& fragmentPath, const std::string& vertexPath,
                            std::optional<ShaderInterface> forced) {
    UserProgram program;
    program.fragment = {fragmentPath, readText(fragmentPath)};
    checkCoreProfile(program.fragment);
    program.ownVertex = !vertexPath.empty();
    if (program.ownVertex) {
        program.vertex = {vertexPath, readText(vertexPath)};
        checkCoreProfile(program.vertex);
    }
    std::vector<std::string> names = declaredUniforms(program.fragment.text);
    if (program.ownVertex) {
        for (const std::string& n : declaredUniforms(program.vertex.text)) if (!declares(names, n)) names.push_back(n);
    }
    if (forced) {
        program.shaderInterface = *forced;
        program.interfaceChoice = "interface " + std::string(toString(*forced)) + " (--interface)";
    } else {
        std::vector<std::string> hw2Seen;
        std::vector<std::string> lectureSeen;
        for (std::string_view m : hw2Marks) if (declares(names, m)) hw2Seen.emplace_back(m);
        for (std::string_view m : lectureMarks) if (declares(names, m)) lectureSeen.emplace_back(m);
        const bool lecture = lectureSeen.size() > hw2Seen.size();
        program.shaderInterface = lecture ? ShaderInterface::lecture : ShaderInterface::hw2;
        const std::vector<std::string>& seen = lecture ? lectureSeen : hw2Seen;
        std::string list;
        for (const std::string& s : seen) list += (list.empty() ? "" : ", ") + s;
        program.interfaceChoice = "interface " + std::string(toString(program.shaderInterface)) +
                                  (seen.empty() ? " (by default: no light uniform of either interface declared)"
                                                : " (detected from the uniforms " + list + ")");
    }
    if (!program.ownVertex) {
        const EmbeddedSource& own = program.shaderInterface == ShaderInterface::hw2 ? glsl::hw2Vertex : glsl::lectureVertex;
        program.vertex = {std::string(own.path), std::string(own.text)};
    }
    for (const std::string& n : names) {
        const auto defined = interfaceUniforms(program.shaderInterface);
        const bool known = std::any_of(defined.begin(), defined.end(), [&](const InterfaceUniform& u) { return u.name == n; });
        if (!known) program.undefinedUniforms.push_back(n);
    }
    return program;
}

std::string interfaceRefusal(ShaderInterface shaderInterface, const scenes::Scene& scene) {
    const std::string name(toString(shaderInterface));
    int directional = 0;
    int point = 0;
    for (const scenes::Light& light : scene.lights) {
        const std::string at = light.location.toString() + ": ";
        if (light.type == scenes::LightType::spot) return at + "the " + name + " interface has no spot lights";
        if (light.isAttenuated()) {
            return at + "the " + name + " interface has no attenuation (the shader would be judged against a formula it "
                   "cannot see); use a scene without 'attenuation'";
        }
        directional += light.type == scenes::LightType::directional;
        point += light.type == scenes::LightType::point;
    }
    const int lights = static_cast<int>(scene.lights.size());
    if (shaderInterface == ShaderInterface::hw2 && lights > hw2LightSlots) {
        return scene.sourceName + ": the hw2 interface has " + std::to_string(hw2LightSlots) + " light slots; this scene has " +
               std::to_string(lights) + " lights";
    }
    if (shaderInterface == ShaderInterface::lecture && (directional > 1 || point > 1)) {
        return scene.sourceName + ": the lecture interface has one directional light (light0) and one point light "
               "(light1); this scene has " + std::to_string(directional) + " directional and " + std::to_string(point) +
               " point lights";
    }
    return {};
}

std::string locateDriverLog(const std::string& log, const std::string& path) {
    static const std::regex located(R"(^\d+:(\d+)\((\d+)\):\s*(.*)$)");
    std::istringstream lines(log);
    std::string out;
    std::string line;
    while (std::getline(lines, line)) {
        if (line.empty()) continue;
        std::smatch m;
        if (std::regex_match(line, m, located)) {
            out += path + ":" + m[1].str() + ":" + m[2].str() + ": " + m[3].str() + "\n";
        } else {
            out += "  " + line + "\n";
        }
    }
    return out;
}

}  // namespace shadecheck::raster
