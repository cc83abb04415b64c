#include "raster/gl_context.h"

#include <array>
#include <stdexcept>

#include "raster/gl.h"
#include "raster/gl_check.h"

namespace shadecheck::raster {
namespace {

std::string glString(GLenum name) {
    const GLubyte* text = glGetString(name);
    return text ? reinterpret_cast<const char*>(text) : std::string();
}

// The context and the 1x1 color buffer OSMesa insists on being made current with; all
// drawing goes to framebuffer objects, so that buffer is never drawn into.
class OsMesaContext {
public:
    OsMesaContext() {
        const int attributes[] = {
            OSMESA_FORMAT, OSMESA_RGBA,
            OSMESA_DEPTH_BITS, 0,
            OSMESA_STENCIL_BITS, 0,
            OSMESA_ACCUM_BITS, 0,
            OSMESA_PROFILE, OSMESA_CORE_PROFILE,
            OSMESA_CONTEXT_MAJOR_VERSION, 3,
            OSMESA_CONTEXT_MINOR_VERSION, 3,
            0,
        };
        context = OSMesaCreateContextAttribs(attributes, nullptr);
        if (!context) {
            throw std::runtime_error("OSMesaCreateContextAttribs failed: no OpenGL 3.3 core context");
        }
        if (!OSMesaMakeCurrent(context, pixel.data(), GL_UNSIGNED_BYTE, 1, 1)) {
            OSMesaDestroyContext(context);
            throw std::runtime_error("OSMesaMakeCurrent failed");
        }
        info.vendor = glString(GL_VENDOR);
        info.renderer = glString(GL_RENDERER);
        info.version = glString(GL_VERSION);
        info.glslVersion = glString(GL_SHADING_LANGUAGE_VERSION);
        if (info.version.empty()) {
            OSMesaDestroyContext(context);
            throw std::runtime_error(
                "glGetString(GL_VERSION) returned NULL: the OSMesa context is not usable");
        }
        glGetIntegerv(GL_MAX_DRAW_BUFFERS, &info.maxDrawBuffers);
        glGetIntegerv(GL_MAX_TEXTURE_SIZE, &info.maxTextureSize);
        checkGl("creating the OSMesa context");
    }
    OsMesaContext(const OsMesaContext&) = delete;
    OsMesaContext& operator=(const OsMesaContext&) = delete;

    GlContextInfo info;

private:
    OSMesaContext context = nullptr;
    std::array<unsigned char, 4> pixel{};
};

}  // namespace

void loadGlLibrary() { glEntryPoints(); }

const GlContextInfo& ensureGlContext() {
    // Created on first use (thread-safe initialisation of a function-local static)
    // and never destroyed: objects holding GL names (a renderer kept in a static, say)
    // may be destroyed at exit in any order, and their glDelete* calls need the
    // context. It stays reachable through this pointer, so leak checkers do not
    // count it; the process's exit releases it.
    static OsMesaContext* context = new OsMesaContext;
    return context->info;
}

}  // namespace shadecheck::raster
