#include "raster/aov_targets.h"

#include <string>

#include "raster/check.h"
#include "raster/gl.h"
#include "raster/gl_check.h"

namespace shadecheck::raster {

std::array<glm::vec4, aovTargets.size()> aovBackground() {
    std::array<glm::vec4, aovTargets.size()> clear{};
    for (std::size_t i = 0; i < aovTargets.size(); ++i) {
        for (int c = 0; c < 4; ++c) {
            const std::string_view name = aovTargets[i].channels[c];
            const bool isId = name == aov::primitiveId || name == aov::objectId;
            clear[i][c] = isId ? aov::noId : 0.0f;
        }
    }
    return clear;
}

void checkOutputLocations(unsigned int program) {
    for (std::size_t i = 0; i < aovTargets.size(); ++i) {
        const std::string output(aovTargets[i].output);
        const GLint location = glGetFragDataLocation(program, output.c_str());
        checkGl("glGetFragDataLocation");
        RASTER_CHECK_EQ(static_cast<long long>(location), static_cast<long long>(i),
                        "fragment output " + output + " (surface.frag vs aov_targets.h)");
    }
}

void readAovTargets(const RenderTargets& targets, image::Frame& frame, ReadbackBuffer& staging) {
    const int w = targets.width();
    const int h = targets.height();
    RASTER_CHECK_EQ(frame.width(), w, "frame width vs render target width");
    RASTER_CHECK_EQ(frame.height(), h, "frame height vs render target height");
    for (std::size_t i = 0; i < aovTargets.size(); ++i) {
        targets.read(static_cast<int>(i), staging);
        std::array<float*, 4> planes{};
        for (int c = 0; c < 4; ++c) {
            const std::string_view name = aovTargets[i].channels[c];
            if (!name.empty()) planes[c] = frame.channel(name).data();
        }
        // One pass over the interleaved rows, scattering each component to its plane.
        for (int y = 0; y < h; ++y) {
            const float* source = staging.data() + static_cast<std::size_t>(h - 1 - y) * w * 4;
            const std::size_t rowStart = static_cast<std::size_t>(y) * w;
            for (int c = 0; c < 4; ++c) {
                float* plane = planes[c];
                if (!plane) continue;
                for (int x = 0; x < w; ++x) plane[rowStart + x] = source[4 * x + c];
            }
        }
    }
}

}  // namespace shadecheck::raster
