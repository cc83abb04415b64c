#include "raster/program.h"

#include <charconv>
#include <sstream>
#include <vector>

#include "raster/gl.h"
#include "raster/gl_check.h"
#include "raster/program_cache.h"

namespace shadecheck::raster {
namespace {

// A shader's or a program's info log, without the driver's terminating NUL.
std::string infoLog(unsigned int object, void (*getLength)(GLuint, GLenum, GLint*),
                    void (*getLog)(GLuint, GLsizei, GLsizei*, GLchar*)) {
    GLint length = 0;
    getLength(object, GL_INFO_LOG_LENGTH, &length);
    std::string log(static_cast<std::size_t>(length > 0 ? length : 1), '\0');
    getLog(object, static_cast<GLsizei>(log.size()), nullptr, log.data());
    log.resize(log.find('\0') == std::string::npos ? log.size() : log.find('\0'));
    return log;
}

// Mesa writes "<source string>:<line>(<column>): error: <message>", the line counted
// in the whole text (see ShaderSource). Each such line is followed by the file, line
// and text it names; other lines are kept as they are.
std::string annotate(const std::string& log, const ShaderSource& source) {
    std::istringstream lines(log);
    std::string out;
    std::string line;
    while (std::getline(lines, line)) {
        out += "  " + line + "\n";
        int sourceString = 0;
        int number = 0;
        const char* begin = line.data();
        const char* end = line.data() + line.size();
        auto [afterString, stringError] = std::from_chars(begin, end, sourceString);
        if (stringError != std::errc() || afterString == end || *afterString != ':') continue;
        auto [afterLine, lineError] = std::from_chars(afterString + 1, end, number);
        if (lineError != std::errc() || afterLine == end || *afterLine != '(') continue;
        std::string where = source.describeLine(number);
        if (!where.empty()) out += "    at " + where + "\n";
    }
    return out;
}

std::string indent(const std::string& log) {
    std::istringstream lines(log);
    std::string out;
    std::string line;
    while (std::getline(lines, line)) out += "  " + line + "\n";
    return out;
}

GlObject compile(GLenum stage, const std::string& name, const ShaderSource& source) {
    GlObject shader = compileShader(stage, source.text());
    GLint compiled = GL_FALSE;
    glGetShaderiv(shader.get(), GL_COMPILE_STATUS, &compiled);
    if (compiled != GL_TRUE) {
        const char* stageName = stage == GL_VERTEX_SHADER ? "vertex" : "fragment";
        throw ShaderError("the " + std::string(stageName) + " shader of program '" + name +
                          "' failed to compile:\n" + annotate(shaderInfoLog(shader.get()), source));
    }
    return shader;
}

}  // namespace

GlObject compileShader(unsigned int stage, const std::string& text) {
    GlObject shader(GlKind::shader, glCreateShader(stage));
    checkGl("glCreateShader");
    const char* pointer = text.c_str();
    const GLint length = static_cast<GLint>(text.size());
    glShaderSource(shader.get(), 1, &pointer, &length);
    glCompileShader(shader.get());
    checkGl("glCompileShader");
    return shader;
}

std::string shaderInfoLog(unsigned int shader) { return infoLog(shader, glGetShaderiv, glGetShaderInfoLog); }

std::string programInfoLog(unsigned int program) { return infoLog(program, glGetProgramiv, glGetProgramInfoLog); }

GlObject buildProgram(const std::string& name, const StageSources& sources, ProgramCache* cache) {
    if (cache) {
        if (GlObject cached = cache->load(sources)) return cached;
    }
    GlObject vertex = compile(GL_VERTEX_SHADER, name, sources.vertex);
    GlObject fragment = compile(GL_FRAGMENT_SHADER, name, sources.fragment);
    GlObject program = GlObject::create(GlKind::program);
    glAttachShader(program.get(), vertex.get());
    glAttachShader(program.get(), fragment.get());
    if (cache) glProgramParameteri(program.get(), GL_PROGRAM_BINARY_RETRIEVABLE_HINT, GL_TRUE);
    glLinkProgram(program.get());
    GLint linked = GL_FALSE;
    glGetProgramiv(program.get(), GL_LINK_STATUS, &linked);
    checkGl("glLinkProgram");
    if (linked != GL_TRUE) {
        // A link error names no source line (it is about the stages' interface).
        throw ShaderError("program '" + name + "' failed to link:\n" + indent(programInfoLog(program.get())));
    }
    // The shaders may go once linked; the program keeps what it needs.
    glDetachShader(program.get(), vertex.get());
    glDetachShader(program.get(), fragment.get());
    checkGl("glDetachShader");
    if (cache) cache->store(program.get(), sources);
    return program;
}

int uniformLocation(unsigned int program, const char* uniform) {
    GLint location = glGetUniformLocation(program, uniform);
    checkGl("glGetUniformLocation");
    if (location < 0) {
        throw std::runtime_error(std::string("uniform '") + uniform + "' is not active in the program");
    }
    return location;
}

}  // namespace shadecheck::raster
