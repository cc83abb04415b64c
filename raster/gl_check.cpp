#include "raster/gl_check.h"

#include <cstdio>
#include <stdexcept>
#include <string>

#include "raster/gl.h"

namespace shadecheck::raster {

std::string glErrorName(unsigned int code) {
    switch (code) {
        case GL_INVALID_ENUM: return "GL_INVALID_ENUM";
        case GL_INVALID_VALUE: return "GL_INVALID_VALUE";
        case GL_INVALID_OPERATION: return "GL_INVALID_OPERATION";
        case GL_INVALID_FRAMEBUFFER_OPERATION: return "GL_INVALID_FRAMEBUFFER_OPERATION";
        case GL_OUT_OF_MEMORY: return "GL_OUT_OF_MEMORY";
        default: break;
    }
    char hex[16];
    std::snprintf(hex, sizeof hex, "0x%04x", code);
    return hex;
}

void checkGl(std::string_view call) {
    GLenum first = glGetError();
    if (first == GL_NO_ERROR) return;
    std::string message = "GL error " + glErrorName(first);
    // GL may hold several flags; drain them so the next check starts clean, and name
    // them all (a bounded loop: a lost context can report errors forever).
    for (int i = 0; i < 16; ++i) {
        GLenum more = glGetError();
        if (more == GL_NO_ERROR) break;
        message += ", " + glErrorName(more);
    }
    message += " after ";
    message += call;
    throw std::runtime_error(message);
}

}  // namespace shadecheck::raster
