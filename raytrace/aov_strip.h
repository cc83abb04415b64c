// A strip of traced pixels gathered per AOV channel, and its copy into the Frame.
#pragma once

#include <vector>

#include <glm/glm.hpp>

#include "image/frame.h"

namespace shadecheck::raytrace {

// One packet's samples: lane i is pixel (i % 4, i / 4) of its 4 x 4 block. Held a
// channel at a time in AovWriter's order, so that a row of the block in one channel is
// 4 adjacent floats, copied into the strip in one move.
struct PacketSamples {
    static constexpr int lanes = 16;
    static constexpr int channelCount = 22;
    // The RGB and XYZ layers, three channels each, from channel 3 * layer; then one
    // channel each for coverage A, depth Z, primID and objectID.
    enum Layer { color, ambient, diffuse, specular, normal, position };
    static constexpr int coverage = 18, depth = 19, primitiveId = 20, objectId = 21;

    void set(Layer layer, int lane, glm::vec3 v) {
        for (int c = 0; c < 3; ++c) values[3 * layer + c][lane] = v[c];
    }
    glm::vec3 get(Layer layer, int lane) const {
        return {values[3 * layer][lane], values[3 * layer + 1][lane], values[3 * layer + 2][lane]};
    }
    // What pixels that no surface covers hold: 0 everywhere, ids image::aov::noId.
    void setBackground();

    alignas(64) float values[channelCount][lanes];
};

// Sixteen packets side by side, 64 x 4 pixels, gathered here and then copied into the
// Frame a channel row at a time. Why: a 1024-pixel row of one channel is one 4 KiB
// page and a frame has 22 channels, so writing each pixel's 22 values straight into
// the Frame touched 88 cache lines on 88 pages per packet, each line a quarter written
// (perf: 40% of a shaded frame). Here a row of one channel is 64 floats, four whole
// lines of the Frame, written with non-temporal stores. The width is measured
// (1M-triangle sphere, one thread, frames alternated in one process): 16 pixels (the
// strip in L1, but 64-byte runs in memory) took 20 ms of a 110 ms frame to copy out,
// 64 pixels 6.5 ms, and 256 (90 KB, in L2) about the same but 1-3 ms more in all.
// Each packet's samples stay in their 4 x 4 order; the copy puts them side by side.
class AovStrip {
public:
    static constexpr int packets = 16;
    static constexpr int width = 4 * packets;
    static constexpr int height = 4;  // one packet of 4 x 4 rays
    static constexpr int channelCount = PacketSamples::channelCount;

    // The samples of the packet at columns 4 k .. 4 k + 3.
    PacketSamples& packet(int k) { return blocks[k]; }
    const PacketSamples& packet(int k) const { return blocks[k]; }

private:
    PacketSamples blocks[packets];
};

// The channels of image/aov.h in a frame, found by name once per frame.
class AovWriter {
public:
    // Throws std::out_of_range naming a channel the frame lacks.
    explicit AovWriter(image::Frame& frame);

    // The strip's first `columns` x `rows` pixels to the frame, at (x0, y0). The copy
    // uses non-temporal stores: call fence() before the frame is read.
    void write(const AovStrip& strip, int x0, int y0, int columns, int rows) const;
    static void fence();

private:
    int frameWidth;
    std::vector<float*> bases;  // AovStrip's channel order
};

}  // namespace shadecheck::raytrace
