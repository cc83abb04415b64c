// A strip of traced pixels gathered per AOV channel, and its copy into the Frame.
#pragma once

#include <cstddef>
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
    // What a pixel that no surface covers holds: 0 everywhere, ids image::aov::noId.
    void setBackground(int lane);

    alignas(64) float values[channelCount][lanes];
};

// Why strips: a 1024-pixel row of one channel is exactly one 4 KiB page, and a frame
// has 22 channels, so writing each pixel's 22 values straight into the Frame from a
// 16 x 16 tile touched 352 pages for 64 bytes each; on these VMs every such TLB miss
// is a nested page walk, and the stores took longer than the rays (perf: 40% of a
// shaded frame). A strip of pixels is gathered here channel by channel and copied out
// one contiguous channel row at a time.
class AovStrip {
public:
    static constexpr int width = 256;
    static constexpr int height = 4;  // one packet of 4 x 4 rays
    static constexpr int channelCount = PacketSamples::channelCount;

    AovStrip();

    // A packet's 4 x 4 samples at columns x .. x + 3 of the strip (x a multiple of 4).
    void put(int x, const PacketSamples& samples);

    // Channel c of row y: `width` floats (the channel order is AovWriter's).
    const float* row(int channel, int y) const {
        return values.data() + static_cast<std::size_t>(channel) * planePitch + static_cast<std::size_t>(y) * width;
    }

private:
    // Planes 4 KiB + 64 bytes apart: at exactly 4 KiB (1024 floats) the 22 planes
    // map to one L1 set, and each of a pixel's 22 stores evicted another.
    static constexpr std::size_t planePitch = static_cast<std::size_t>(width) * height + 16;
    float* plane(int channel) { return values.data() + static_cast<std::size_t>(channel) * planePitch; }

    std::vector<float> values;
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
