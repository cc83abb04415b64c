// An offscreen framebuffer: several RGBA32F color attachments and a 32-bit float depth.
#pragma once

#include <span>
#include <vector>

#include <glm/glm.hpp>

#include "image/plane_allocator.h"
#include "raster/gl_object.h"

namespace shadecheck::raster {

// What an attachment is read into: on image's plane allocator, whose huge pages cost a
// fraction of the faults of fresh 4 KiB ones (plane_allocator.h).
using ReadbackBuffer = std::vector<float, image::PlaneAllocator<float>>;

// Float targets throughout, so nothing is clamped or quantized before a PNG is
// written (PLATFORM_FACTS: RGBA32F reads back 2.5, -1 and 1e30 exactly).
class RenderTargets {
public:
    explicit RenderTargets(int attachmentCount);

    // Allocates the attachments at width x height; does nothing if the size is
    // unchanged (fresh memory is slow on these machines, so buffers are kept).
    void resize(int width, int height);

    // Binds the framebuffer for drawing into every attachment, sets the viewport, and
    // clears attachment i to clearColors[i] and depth to 1 (the far plane).
    void bindAndClear(std::span<const glm::vec4> clearColors);

    // Reads one attachment (after drawing has finished) into rgba, resized to
    // width * height * 4 and reused between calls: GL's order, row 0 at the BOTTOM.
    void read(int attachment, ReadbackBuffer& rgba) const;
    // The depth buffer, as read() does (1 where nothing was drawn): the coverage of a
    // program whose color outputs say nothing about it (a user's, verify --shader).
    void readDepth(ReadbackBuffer& depth) const;

    int width() const { return w; }
    int height() const { return h; }
    int attachmentCount() const { return static_cast<int>(colors.size()); }

private:
    GlObject framebuffer;
    std::vector<GlObject> colors;
    GlObject depth;
    int w = 0;
    int h = 0;
};

}  // namespace shadecheck::raster
