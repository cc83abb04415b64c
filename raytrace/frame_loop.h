// The frame loop: tiles of pixels over threads, packets within tiles, AOVs out.
#pragma once

#include <vector>

#include <tbb/task_arena.h>

#include "image/frame.h"
#include "raytrace/block_tracer.h"
#include "raytrace/camera_rays.h"
#include "raytrace/eye_scene.h"
#include "raytrace/lights.h"
#include "raytrace/vertex_shades.h"

namespace shadecheck::raytrace {

// Renders every pixel of frame (which has the channels of aov::makeRenderFrame and
// the camera's size) on the threads of `arena`, and returns the rays cast. Every
// channel of every pixel is written, background included, so a frame can be reused.
// The arena is the caller's so that it outlives one frame: TBB hands its workers to a
// new arena lazily; in a probe on this 2-core VM the worker did as little as 12% of
// the work with a fresh arena per frame and 49% with one arena kept across frames
// (it varied with the machine's load; the kept arena never did worse).
// vertexShades (null: the plain path) is made ready for this frame (beginFrame) and
// shared by the threads: see raytrace/vertex_shades.h.
RayCounts renderFrame(const EyeScene& scene, const CameraRays& camera, const std::vector<TraceLight>& lights,
                      const TraceSettings& settings, tbb::task_arena& arena, image::Frame& frame,
                      VertexShades* vertexShades = nullptr);

}  // namespace shadecheck::raytrace
