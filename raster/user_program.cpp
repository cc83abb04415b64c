#include "raster/user_program.h"

#include <algorithm>
#include <cctype>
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

bool isWordCharacter(char c) { return std::isalnum(static_cast<unsigned char>(c)) != 0 || c == '_'; }

// Where the scope that is open at `at` closes (the matching '}'), or text's end.
std::size_t scopeEnd(std::string_view text, std::size_t at) {
    int depth = 0;
    for (std::size_t i = at; i < text.size(); ++i) {
        if (text[i] == '{') ++depth;
        if (text[i] == '}' && depth-- == 0) return i;
    }
    return text.size();
}

// Whether `at` lies in a function body: inside braces, the innermost not a struct's.
bool inFunctionBody(std::string_view text, std::size_t at) {
    int depth = 0;
    std::size_t open = std::string_view::npos;
    for (std::size_t i = at; i-- > 0;) {
        if (text[i] == '}') ++depth;
        if (text[i] == '{' && depth-- == 0) {
            open = i;
            break;
        }
    }
    if (open == std::string_view::npos) return false;
    static const std::regex structHead(R"(\bstruct\s+\w*\s*$)");
    const std::string before(text.substr(0, open));
    return !std::regex_search(before, structHead);
}

// Whether the use of a name at [at, at + length) reads it for sure (see uninitializedReads).
bool surelyReads(std::string_view text, std::size_t at, std::size_t length) {
    std::size_t after = at + length;
    if (at >= 2 && (text.substr(at - 2, 2) == "++" || text.substr(at - 2, 2) == "--")) return true;
    // Past a swizzle or an index: `result.rgb += `, `sum[i] += ` still read.
    while (after < text.size()) {
        if (std::isspace(static_cast<unsigned char>(text[after]))) {
            ++after;
        } else if (text[after] == '.') {
            ++after;
            while (after < text.size() && isWordCharacter(text[after])) ++after;
        } else if (text[after] == '[') {
            after = text.find(']', after);
            after = after == std::string_view::npos ? text.size() : after + 1;
        } else {
            break;
        }
    }
    const std::string_view next = text.substr(after, 2);
    if (next == "++" || next == "--") return true;
    if (next.size() == 2 && next[1] == '=' && std::string_view("+-*/%").find(next[0]) != std::string_view::npos) return true;
    if (!next.empty() && next[0] == '=' && next != "==") return false;  // a write
    // The statement so far: after an assignment's '=' or a return, the name is read.
    std::size_t start = at;
    while (start > 0 && text[start - 1] != ';' && text[start - 1] != '{' && text[start - 1] != '}') --start;
    const std::string statement(text.substr(start, at - start));
    static const std::regex assignedOrReturned(R"((^|[^=!<>+\-*/%])=([^=]|$)|\breturn\b)");
    return std::regex_search(statement, assignedOrReturned);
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

std::vector<UninitializedRead> uninitializedReads(std::string_view source) {
    const std::string code = withoutComments(source);
    const std::string_view text(code);
    static const std::regex declaration(R"(\b(?:float|int|uint|bool|[biu]?vec[234]|mat[234])\s+(\w+)\s*;)");
    std::vector<UninitializedRead> reads;
    for (auto it = std::sregex_iterator(code.begin(), code.end(), declaration); it != std::sregex_iterator(); ++it) {
        const auto declaredAt = static_cast<std::size_t>(it->position(0));
        if (!inFunctionBody(text, declaredAt)) continue;
        const std::string name = (*it)[1].str();
        const std::size_t from = declaredAt + static_cast<std::size_t>(it->length(0));
        const std::size_t end = scopeEnd(text, from);
        for (std::size_t at = text.find(name, from); at < end; at = text.find(name, at + 1)) {
            const bool whole = (at == 0 || !isWordCharacter(text[at - 1])) &&
                               (at + name.size() >= text.size() || !isWordCharacter(text[at + name.size()]));
            if (!whole) continue;
            if (surelyReads(text, at, name.size())) {
                const std::size_t lineStart = text.rfind('\n', at);
                const int column = static_cast<int>(at - (lineStart == std::string_view::npos ? 0 : lineStart + 1)) + 1;
                reads.push_back({name, lineOf(text, at), column, lineOf(text, declaredAt)});
            }
            break;  // only the first use tells
        }
    }
    return reads;
}

std::vector<std::string> locatedUninitializedReads(const UserShaderFile& file) {
    std::vector<std::string> lines;
    for (const UninitializedRead& read : uninitializedReads(file.text)) {
        lines.push_back(file.path + ":" + std::to_string(read.line) + ":" + std::to_string(read.column) + ": '" +
                        read.name + "' is read before it is written (declared at line " +
                        std::to_string(read.declaredLine) + " without a value)");
    }
    return lines;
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
    program.uninitializedReads = locatedUninitializedReads(program.fragment);
    if (program.ownVertex) {
        for (std::string& line : locatedUninitializedReads(program.vertex)) program.uninitializedReads.push_back(line);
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
