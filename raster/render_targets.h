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

    // Makes the frame width x height: drawn, cleared and read in the bottom-left corner
    // of the attachments, which are kept while frames fit in them and are otherwise made
    // anew at the frame's size. Fresh memory is slow here (PLATFORM_FACTS; 30 MB at
    // 640x480), and a batch of scenes of several sizes mostly fits the first large one.
    void resize(int width, int height);

    // Binds the framebuffer for drawing into every attachment, sets the viewport and
    // the scissor to the frame (they stay set for the draw), and clears attachment i to
    // clearColors[i] and depth to 1 (the far plane).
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
    int w = 0;  // the frame
    int h = 0;
    int allocatedWidth = 0;  // the attachments
    int allocatedHeight = 0;
};

}  // namespace shadecheck::raster
