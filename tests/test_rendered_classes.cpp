// Pixel classes on frames the engines render, as users bring them: dense meshes, small
// images, high tessellation, face normals. Whatever the size or the mesh, the
// implementation comparison judges nearly every covered pixel (interior: the same
// triangle at the centre in both frames) and holds it to the budget; the model
// comparison has no seams (mesh edges are not edges of the true surface).
#include <string>

#include <gtest/gtest.h>

#include "compare/compare.h"
#include "compare/metrics.h"
#include "raster/raster_renderer.h"
#include "raytrace/tracer.h"
#include "scenes/parser.h"
#include "shading/precision_budget.h"

namespace {

using namespace shadecheck;

struct RenderedCase {
    const char* name;
    const char* scene;  // under scenes/catalog/
    int width, height;
    int tessellation;   // 0: the scene's own
    scenes::ShadingMode mode;
};

std::ostream& operator<<(std::ostream& out, const RenderedCase& c) { return out << c.name; }

class RenderedClasses : public ::testing::TestWithParam<RenderedCase> {
protected:
    static raster::RasterRenderer& raster() {
        static raster::RasterRenderer renderer;
        return renderer;
    }
};

double covered(const compare::Result& r) {
    return *compare::metricValue(r, "interior.pixels") + *compare::metricValue(r, "seam.pixels") +
           *compare::metricValue(r, "edge.pixels") + *compare::metricValue(r, "coverage.pixels");
}

TEST_P(RenderedClasses, InteriorIsNearlyEveryCoveredPixelAndWithinTheBudget) {
    const RenderedCase& c = GetParam();
    scenes::ParseOptions parse;
    parse.width = c.width;
    parse.height = c.height;
    if (c.tessellation > 0) parse.tessellationLevel = c.tessellation;
    const scenes::Scene scene =
        scenes::parseSceneFile(std::string(SHADECHECK_SOURCE_DIR) + "/scenes/catalog/" + c.scene, parse);
    const image::Frame rasterFrame = raster().render(scene, c.mode);
    raytrace::TraceOptions options;
    options.allowedEffects = raster::RasterRenderer::renderedEffects();
    options.shading = raytrace::traceShadingFor(c.mode);
    const image::Frame trace = raytrace::trace(scene, options);
    options.shading = raytrace::TraceShading::exact;
    const image::Frame exact = raytrace::trace(scene, options);

    const compare::Result implementation = compare::compare(trace, rasterFrame);
    ASSERT_EQ(implementation.surfaces, compare::SurfaceMatch::sameMesh);
    const double interior = *compare::metricValue(implementation, "interior.pixels");
    ASSERT_GT(covered(implementation), 0.0);
    EXPECT_GE(interior, 0.95 * covered(implementation)) << "interior " << interior << " of " << covered(implementation);
    EXPECT_EQ(*compare::metricValue(implementation, "edge.pixels"), 0.0);
    const auto max = compare::metricValue(implementation, "interior.max");
    ASSERT_TRUE(max) << "the budget gate cannot be measured";
    EXPECT_LE(*max, shading::implementationErrorBudget(scene.maxShininess(), scene.lightingScale()));

    const compare::Result model = compare::compare(exact, rasterFrame);
    ASSERT_EQ(model.surfaces, compare::SurfaceMatch::trueSurface);
    EXPECT_EQ(*compare::metricValue(model, "seam.pixels"), 0.0);
    // Measurable at any size; at 64x48 the one-pixel rim around a silhouette (edge) and a
    // coarse polygon against the true sphere (coverage) are a large share of the pixels.
    EXPECT_GT(*compare::metricValue(model, "interior.pixels"), 0.0);
}

using scenes::ShadingMode;
INSTANTIATE_TEST_SUITE_P(
    UsersScenes, RenderedClasses,
    ::testing::Values(
        RenderedCase{"DenseFaceNormalsFlat", "dense/bumpy-blob.scene", 320, 240, 0, ShadingMode::flat},
        RenderedCase{"DenseFaceNormalsGouraud", "dense/bumpy-blob.scene", 320, 240, 0, ShadingMode::gouraud},
        RenderedCase{"DenseFaceNormalsPhong64x48", "dense/bumpy-blob.scene", 64, 48, 0, ShadingMode::phong},
        RenderedCase{"LecturePhong64x48", "lecture/mytest3.scene", 64, 48, 0, ShadingMode::phong},
        RenderedCase{"LectureGouraud320x240", "lecture/mytest3.scene", 320, 240, 0, ShadingMode::gouraud},
        RenderedCase{"SphereTessellation400", "artifacts/missed-highlight.scene", 320, 240, 400, ShadingMode::phong},
        RenderedCase{"SphereTessellation1Flat", "artifacts/missed-highlight.scene", 64, 48, 1, ShadingMode::flat},
        RenderedCase{"AttenuatedSphereGouraud", "analytic/sphere-point-attenuation.scene", 64, 48, 0, ShadingMode::gouraud}),
    [](const auto& info) { return std::string(info.param.name); });

}  // namespace
