// The process-wide headless OpenGL context: OSMesa, core profile, llvmpipe.
#pragma once

#include <string>

namespace shadecheck::raster {

// What the context turned out to be, for logs, reports and test messages.
struct GlContextInfo {
    std::string vendor;
    std::string renderer;      // "llvmpipe (LLVM 15.0.6, 256 bits)"
    std::string version;       // "4.5 (Core Profile) Mesa 22.3.6"
    std::string glslVersion;   // "4.50"
    int maxDrawBuffers = 0;
    int maxTextureSize = 0;
};

// Makes the process's one OSMesa context current, creating it on first use: a core
// profile of at least 3.3 (OSMesaCreateContextAttribs; llvmpipe answers with 4.5),
// with no window and no default depth buffer (rendering goes to framebuffer objects).
// Later calls only return. The context lives until the process exits (it is never
// destroyed, so GL objects may be released at any time) and is used from one thread
// at a time. Throws std::runtime_error if libOSMesa cannot be loaded or cannot make the
// context.
const GlContextInfo& ensureGlContext();

// Loads libOSMesa (and with it LLVM: tens of milliseconds) without making the context,
// so that a caller can have it done on another thread beside other work. Thread-safe;
// ensureGlContext loads it itself when nobody did. Throws as ensureGlContext.
void loadGlLibrary();

}  // namespace shadecheck::raster
