#include "raster/gl_object.h"

#include <stdexcept>

#include "raster/gl.h"
#include "raster/gl_check.h"

namespace shadecheck::raster {

void GlObject::reset() {
    if (name == 0) return;
    switch (kind) {
        case GlKind::buffer: glDeleteBuffers(1, &name); break;
        case GlKind::vertexArray: glDeleteVertexArrays(1, &name); break;
        case GlKind::texture: glDeleteTextures(1, &name); break;
        case GlKind::framebuffer: glDeleteFramebuffers(1, &name); break;
        case GlKind::renderbuffer: glDeleteRenderbuffers(1, &name); break;
        case GlKind::shader: glDeleteShader(name); break;
        case GlKind::program: glDeleteProgram(name); break;
    }
    name = 0;
}

GlObject GlObject::create(GlKind kind) {
    GLuint name = 0;
    switch (kind) {
        case GlKind::buffer: glGenBuffers(1, &name); break;
        case GlKind::vertexArray: glGenVertexArrays(1, &name); break;
        case GlKind::texture: glGenTextures(1, &name); break;
        case GlKind::framebuffer: glGenFramebuffers(1, &name); break;
        case GlKind::renderbuffer: glGenRenderbuffers(1, &name); break;
        case GlKind::shader:  // needs its stage: GlObject(GlKind::shader, glCreateShader(stage))
            throw std::logic_error("GlObject::create: shaders are made with glCreateShader");
        case GlKind::program: name = glCreateProgram(); break;
    }
    checkGl("glGen*/glCreateProgram");
    return GlObject(kind, name);
}

}  // namespace shadecheck::raster
