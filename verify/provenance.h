// The provenance records of verify's runs, cases and frames (README, "Provenance"):
// what the engines say of themselves, with the build's facts and the inputs' hashes.
#pragma once

#include <string>

#include "image/provenance.h"
#include "raster/raster_renderer.h"
#include "raytrace/tracer.h"
#include "scenes/scene.h"

namespace shadecheck::verify {

// scene.file, the path as given, and scene.sha256, the SHA-256 of its bytes; for a
// file that cannot be read, scene.sha256 says why instead ("unavailable: ...").
image::Provenance sceneProvenance(const std::string& path);

// What every case of a verify run shares: image::buildProvenance(), then the
// rasterizer's record and the tracer's (at verify's threads: all cores).
image::Provenance runProvenance();

// One case beyond its run: sceneProvenance of the scene's file, shader.sha256 of the
// program the rasterizer compiles for mode, and raster.mutation when one is planted.
image::Provenance caseProvenance(const scenes::Scene& scene, scenes::ShadingMode mode,
                                 const raster::RasterRenderer& raster);

// The whole record of one frame, for its EXR header (`render`): the build's facts, the
// engine's and the case's (the tracer's frame has no shader).
image::Provenance rasterFrameProvenance(const raster::RasterRenderer& raster, const scenes::Scene& scene,
                                        scenes::ShadingMode mode);
image::Provenance traceFrameProvenance(const scenes::Scene& scene, const raytrace::TraceOptions& options);

}  // namespace shadecheck::verify
