#include <dlfcn.h>

#include <stdexcept>
#include <string>

#include "raster/gl_entry_points.h"

namespace shadecheck::raster {
namespace {

// Resolves every entry point of the list, or names the first one missing.
GlEntryPoints loadEntryPoints() {
    // The runtime name (SONAME) of the library CMake found, e.g. "libOSMesa.so.8".
    void* library = dlopen(SHADECHECK_OSMESA_LIBRARY, RTLD_NOW | RTLD_LOCAL);
    if (!library) {
        const char* why = dlerror();
        throw std::runtime_error(std::string("cannot load " SHADECHECK_OSMESA_LIBRARY " (OSMesa, the GL pipeline): ") +
                                 (why ? why : "unknown reason"));
    }
    GlEntryPoints points;
    // A function pointer from dlsym's void*: POSIX guarantees the conversion.
#define SHADECHECK_GL_RESOLVE(name)                                                                       \
    points.name = reinterpret_cast<decltype(points.name)>(dlsym(library, #name));                         \
    if (!points.name) {                                                                                   \
        throw std::runtime_error("the entry point " #name " is missing from " SHADECHECK_OSMESA_LIBRARY); \
    }
    SHADECHECK_GL_ENTRY_POINTS(SHADECHECK_GL_RESOLVE)
#undef SHADECHECK_GL_RESOLVE
    // The library stays loaded until the process exits: the context lives as long
    // (gl_context.h), and leak checkers name its frames only while it is mapped.
    return points;
}

}  // namespace

const GlEntryPoints& glEntryPoints() {
    static const GlEntryPoints points = loadEntryPoints();
    return points;
}

}  // namespace shadecheck::raster
