// A strip of traced pixels gathered per AOV channel, and its copy into the Frame.
#pragma once

#include <cstddef>
#include <vector>

#include "image/frame.h"
#include "raytrace/block_tracer.h"

namespace shadecheck::raytrace {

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
    static constexpr int channelCount = 22;

    AovStrip();

    // The sample of the pixel at column x, row y of the strip.
    void put(int x, int y, const PixelSample& sample);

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
