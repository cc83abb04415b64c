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

// A tile, the unit of TBB's work, is 256 x 4 pixels: 4 AovStrips side by side, 64
// packets of 4 x 4 rays. That is ~1000 rays (~50 us of work), so TBB's per-task cost
// is noise, and a 1024 x 1024 frame still has 1024 tiles to balance across threads.
// Each tile is independent of the others and of the thread that traces it, so the
// frame is the same bits for any thread count.
constexpr int packetSide = 4;
constexpr int tileWidth = 256;
constexpr int tileHeight = AovStrip::height;
static_assert(packetSide * packetSide == BlockTracer::lanes);
static_assert(AovStrip::height == packetSide && AovStrip::width == AovStrip::packets * packetSide);
static_assert(tileWidth % AovStrip::width == 0);

}  // namespace

RayCounts renderFrame(const EyeScene& scene, const CameraRays& camera, const std::vector<TraceLight>& lights,
                      const TraceSettings& settings, tbb::task_arena& arena, image::Frame& frame,
                      VertexShades* vertexShades) {
    const int width = camera.width();
    const int height = camera.height();
    if (frame.width() != width || frame.height() != height) {
        throw std::invalid_argument("renderFrame: frame is " + std::to_string(frame.width()) + "x" +
                                    std::to_string(frame.height()) + ", camera " + std::to_string(width) + "x" +
                                    std::to_string(height));
    }
    const AovWriter writer(frame);
    const int tilesX = (width + tileWidth - 1) / tileWidth;
    const int tilesY = (height + tileHeight - 1) / tileHeight;
    std::atomic<std::uint64_t> primary{0}, shadow{0}, reflection{0};
    if (vertexShades) vertexShades->beginFrame();

    auto renderTiles = [&](const tbb::blocked_range<int>& range) {
        ScopedFlushDenormals flush;
        BlockTracer tracer(scene, lights, settings, vertexShades);
        RayCounts counts;
        AovStrip strip;
        PrimaryRays rays;
        BlockTracer::PrimaryHits hits[2];
        for (int tile = range.begin(); tile != range.end(); ++tile) {
            const int tileX = (tile % tilesX) * tileWidth;
            const int y0 = (tile / tilesX) * tileHeight;
            const int tileColumns = std::min(tileWidth, width - tileX);
            const int rows = std::min(tileHeight, height - y0);
            for (int x0 = tileX; x0 < tileX + tileColumns; x0 += AovStrip::width) {
                const int columns = std::min(AovStrip::width, tileX + tileColumns - x0);
                // Each packet is cast before the one before it is finished (see
                // BlockTracer::castPrimary), alternating between two slots.
                const int packets = (columns + packetSide - 1) / packetSide;
                camera.block(x0, y0, rays);
                tracer.castPrimary(rays, camera.tnear(), camera.tfar(), hits[0], counts);
                for (int k = 0; k < packets; ++k) {
                    if (k + 1 < packets) {
                        camera.block(x0 + (k + 1) * packetSide, y0, rays);
                        tracer.castPrimary(rays, camera.tnear(), camera.tfar(), hits[(k + 1) % 2], counts);
                    }
                    tracer.finish(hits[k % 2], strip.packet(k), counts);
                }
                writer.write(strip, x0, y0, columns, rows);
            }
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
