#include "raytrace/frame_loop.h"

#include <algorithm>
#include <atomic>
#include <stdexcept>
#include <string>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include "raytrace/aov_strip.h"
#include "raytrace/fp_mode.h"

namespace shadecheck::raytrace {

namespace {

// Tiles are AovStrips: 256 x 4 pixels, a row of 64 packets of 4 x 4 rays. That is
// ~1000 rays (~50 us of work), so TBB's per-task cost is noise, and a 1024 x 1024
// frame still has 1024 tiles to balance across threads. Each tile is independent of
// the others and of the thread that traces it, so the frame is the same bits for any
// thread count.
constexpr int packetSide = 4;
static_assert(packetSide * packetSide == BlockTracer::lanes);
static_assert(AovStrip::height == packetSide);

}  // namespace

RayCounts renderFrame(const EyeScene& scene, const CameraRays& camera, const std::vector<TraceLight>& lights,
                      const TraceSettings& settings, tbb::task_arena& arena, image::Frame& frame) {
    const int width = camera.width();
    const int height = camera.height();
    if (frame.width() != width || frame.height() != height) {
        throw std::invalid_argument("renderFrame: frame is " + std::to_string(frame.width()) + "x" +
                                    std::to_string(frame.height()) + ", camera " + std::to_string(width) + "x" +
                                    std::to_string(height));
    }
    const AovWriter writer(frame);
    const int tilesX = (width + AovStrip::width - 1) / AovStrip::width;
    const int tilesY = (height + AovStrip::height - 1) / AovStrip::height;
    std::atomic<std::uint64_t> primary{0}, shadow{0}, reflection{0};

    auto renderTiles = [&](const tbb::blocked_range<int>& range) {
        ScopedFlushDenormals flush;
        BlockTracer tracer(scene, lights, settings);
        RayCounts counts;
        AovStrip strip;
        glm::vec3 directions[BlockTracer::lanes];
        bool active[BlockTracer::lanes];
        PacketSamples samples;
        for (int tile = range.begin(); tile != range.end(); ++tile) {
            const int x0 = (tile % tilesX) * AovStrip::width;
            const int y0 = (tile / tilesX) * AovStrip::height;
            const int columns = std::min(AovStrip::width, width - x0);
            const int rows = std::min(AovStrip::height, height - y0);
            for (int px = 0; px < columns; px += packetSide) {
                // Lane i is pixel (x0 + px + i % 4, y0 + i / 4): a 4 x 4 block.
                for (int i = 0; i < BlockTracer::lanes; ++i) {
                    const int x = px + i % packetSide;
                    const int y = i / packetSide;
                    active[i] = x < columns && y < rows;
                    if (active[i]) directions[i] = camera.direction(x0 + x, y0 + y);
                }
                tracer.trace(directions, active, camera.tnear(), camera.tfar(), samples, counts);
                strip.put(px, samples);
            }
            writer.write(strip, x0, y0, columns, rows);
        }
        AovWriter::fence();  // this task's streamed stores are visible before it ends
        primary += counts.primary;
        shadow += counts.shadow;
        reflection += counts.reflection;
    };

    arena.execute([&] { tbb::parallel_for(tbb::blocked_range<int>(0, tilesX * tilesY), renderTiles); });
    return {primary.load(), shadow.load(), reflection.load()};
}

}  // namespace shadecheck::raytrace
