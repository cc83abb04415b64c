// The Embree ray tracer: the shared formulas at the true hit point, every shading mode.
#pragma once

#include <cstdint>
#include <optional>
#include <string_view>

#include "image/frame.h"
#include "scenes/scene.h"

namespace shadecheck::raytrace {

// The raster modes' exact counterparts, plus `exact`: the true surface (analytic
// spheres and ellipsoids, interpolated normals on meshes), the reference for model error.
enum class TraceShading { flat, gouraud, phong, exact };

std::string_view toString(TraceShading shading);
std::optional<TraceShading> parseTraceShading(std::string_view word);

struct TraceOptions {
    TraceShading shading = TraceShading::phong;
    // The effects to simulate: those the scene calls for, intersected with these.
    scenes::Effects allowedEffects{true, true, true, true};
    int threads = 0;  // 0: all cores
};

// What one trace did.
struct TraceStats {
    scenes::Effects simulated;  // the effects actually simulated
    std::uint64_t primaryRays = 0;
    std::uint64_t shadowRays = 0;
    std::uint64_t reflectionRays = 0;
    double buildMs = 0.0;  // BVH build
    double traceMs = 0.0;  // rays and shading
};

// Renders the scene at scene.width x scene.height into a frame with the channels of
// image/aov.h; the frame's metadata names the effects simulated.
image::Frame trace(const scenes::Scene& scene, const TraceOptions& options, TraceStats* stats = nullptr);

}  // namespace shadecheck::raytrace
