// The OpenGL (GLSL 3.30 core on OSMesa/llvmpipe) renderer: flat, Gouraud and Phong.
#pragma once

#include <memory>

#include "image/frame.h"
#include "scenes/scene.h"

namespace shadecheck::raster {

// Wall-clock milliseconds of each stage of one render.
struct RasterTimings {
    double setupMs = 0.0;     // context (first use only) and program build
    double uploadMs = 0.0;    // vertex buffers
    double drawMs = 0.0;      // draw calls, finished (glFinish)
    double readbackMs = 0.0;  // glReadPixels of every render target into the Frame
};

// One offscreen GL context for the process, created on first use and reused across
// frames and scenes. Not thread-safe: render from one thread.
class RasterRenderer {
public:
    RasterRenderer();
    ~RasterRenderer();
    RasterRenderer(const RasterRenderer&) = delete;
    RasterRenderer& operator=(const RasterRenderer&) = delete;

    // Renders the scene at scene.width x scene.height in the given mode into a frame
    // with the channels of image/aov.h. Throws std::runtime_error with the driver's log
    // if a shader fails to compile or link, or on a GL error.
    image::Frame render(const scenes::Scene& scene, scenes::ShadingMode mode, RasterTimings* timings = nullptr);

private:
    struct Context;
    std::unique_ptr<Context> context;
};

}  // namespace shadecheck::raster
