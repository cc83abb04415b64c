// Compiling and linking GLSL programs, with the driver's log traced to source lines.
#pragma once

#include <stdexcept>
#include <string>

#include "raster/gl_object.h"
#include "raster/shader_source.h"

namespace shadecheck::raster {

// A shader that failed to compile or a program that failed to link. what() holds
// the program's name, the driver's log, and for each log line that names a source
// line ("0:12(5): error: ...") that line's file, number and text.
class ShaderError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

class ProgramCache;

// Compiles both stages and links them. `name` says which program this is in errors
// ("phong 1d 1p 0s"). With a cache, loads the program from it instead where it can, and
// stores what it links. Throws ShaderError; GL errors throw std::runtime_error.
GlObject buildProgram(const std::string& name, const StageSources& sources, ProgramCache* cache = nullptr);

// Compiles one stage's text; the caller reads GL_COMPILE_STATUS and the log (GL errors throw).
GlObject compileShader(unsigned int stage, const std::string& text);

// The driver's info log of a compiled shader or a linked program, as it wrote it.
std::string shaderInfoLog(unsigned int shader);
std::string programInfoLog(unsigned int program);

// glGetUniformLocation that throws std::runtime_error if the uniform is not active.
int uniformLocation(unsigned int program, const char* uniform);

}  // namespace shadecheck::raster
