#include "verify/provenance.h"

#include "image/image_error.h"
#include "image/sha256.h"
#include "raster/mutation.h"
#include "verify/shader_scenes.h"

namespace shadecheck::verify {

image::Provenance sceneProvenance(const std::string& path) {
    image::Provenance record;
    record.set("scene.file", path);
    if (const std::optional<std::string_view> shipped = shippedSceneText(path)) {
        record.set("scene.sha256", image::sha256Hex(*shipped));  // built in: the same bytes as the file
        return record;
    }
    try {
        record.set("scene.sha256", image::fileSha256(path));
    } catch (const image::FileError& error) {
        record.set("scene.sha256", "unavailable: " + error.reason());
    }
    return record;
}

image::Provenance runProvenance() {
    image::Provenance record = image::buildProvenance();
    record.append(raster::RasterRenderer::provenance());
    record.append(raytrace::provenance());
    return record;
}

image::Provenance caseProvenance(const scenes::Scene& scene, scenes::ShadingMode mode,
                                 const raster::RasterRenderer& raster) {
    image::Provenance record = sceneProvenance(scene.sourceName);
    record.set("shader.sha256", raster.shaderSha256(scene, mode));
    if (const raster::Mutation* mutation = raster.mutation()) record.set("raster.mutation", mutation->name);
    return record;
}

image::Provenance rasterFrameProvenance(const raster::RasterRenderer& raster, const scenes::Scene& scene,
                                        scenes::ShadingMode mode) {
    image::Provenance record = image::buildProvenance();
    record.append(raster::RasterRenderer::provenance());
    record.append(caseProvenance(scene, mode, raster));
    return record;
}

image::Provenance traceFrameProvenance(const scenes::Scene& scene, const raytrace::TraceOptions& options) {
    image::Provenance record = image::buildProvenance();
    record.append(raytrace::provenance(options));
    record.append(sceneProvenance(scene.sourceName));
    return record;
}

}  // namespace shadecheck::verify
