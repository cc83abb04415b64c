// What the engines and verify/ put in the provenance record (verify/provenance.h):
// the GL context's strings, Embree's version and packets, the shader sources' hash
// (it follows the program and any mutation) and the scene file's hash.
#include <string>

#include <embree3/rtcore_config.h>
#include <gtest/gtest.h>

#include "raster/gl_context.h"
#include "raster/mutation.h"
#include "raster/raster_renderer.h"
#include "raster/shader_source.h"
#include "raytrace/tracer.h"
#include "scenes/parser.h"
#include "support/run_command.h"
#include "support/temp_dir.h"
#include "verify/provenance.h"

namespace {

using namespace shadecheck;
using test_support::runCommand;
using test_support::TempDir;

const std::string quad = SHADECHECK_SOURCE_DIR "/scenes/catalog/analytic/quad-directional.scene";

// The SHA-256 sha256sum computes for bytes, written to a file first: a second opinion.
std::string sha256sumOf(const TempDir& dir, const std::string& bytes) {
    const std::string path = dir.write("hashed", bytes);
    const auto sum = runCommand("sha256sum '" + path + "'");
    EXPECT_EQ(sum.exitCode, 0) << sum.err;
    return sum.out.substr(0, 64);
}

TEST(EngineProvenance, TheRasterizerReportsItsContext) {
    const image::Provenance record = raster::RasterRenderer::provenance();
    const raster::GlContextInfo& info = raster::ensureGlContext();
    EXPECT_EQ(*record.find("gl.renderer"), info.renderer);
    EXPECT_EQ(*record.find("gl.version"), info.version);
    EXPECT_NE(record.find("gl.version")->find("Mesa"), std::string::npos) << *record.find("gl.version");
    ASSERT_NE(record.find("raster.threads"), nullptr);
}

TEST(EngineProvenance, TheTracerReportsEmbreesVersionAndThreads) {
    raytrace::TraceOptions options;
    options.threads = 3;
    const image::Provenance record = raytrace::provenance(options);
    // The library run against the header built with: Debian's package keeps them together.
    EXPECT_EQ(*record.find("embree.version"), RTC_VERSION_STRING);
    EXPECT_NE(*record.find("embree.native_packets"), "none");
    ASSERT_NE(record.find("embree.isa"), nullptr);
    EXPECT_EQ(*record.find("trace.threads"), "3");
}

// The hash is of the text handed to the driver: vertex stage, then fragment stage.
TEST(EngineProvenance, TheShaderHashIsOfTheCompiledSourcesAndFollowsAMutation) {
    TempDir dir("engine-provenance");
    const scenes::Scene scene = scenes::parseSceneFile(quad);
    raster::RasterRenderer renderer;
    const raster::StageSources sources =
        raster::surfaceSources(raster::programKeyFor(scene, raster::ProgramKind::phong));
    const std::string phong = renderer.shaderSha256(scene, scenes::ShadingMode::phong);
    EXPECT_EQ(phong, sha256sumOf(dir, sources.vertex.text() + sources.fragment.text()));
    EXPECT_NE(renderer.shaderSha256(scene, scenes::ShadingMode::gouraud), phong);

    // A mutant that edits the GLSL changes the hash, and its name joins the case's record.
    const raster::Mutation* edited = nullptr;
    for (const raster::Mutation& m : raster::shadingMutants()) {
        if (!m.edits.empty()) edited = &m;
    }
    ASSERT_NE(edited, nullptr);
    renderer.setMutation(edited);
    EXPECT_NE(renderer.shaderSha256(scene, scenes::ShadingMode::phong), phong);
    const image::Provenance mutated = verify::caseProvenance(scene, scenes::ShadingMode::phong, renderer);
    EXPECT_EQ(*mutated.find("raster.mutation"), edited->name);
    renderer.setMutation(nullptr);
    EXPECT_EQ(renderer.shaderSha256(scene, scenes::ShadingMode::phong), phong);
    EXPECT_EQ(verify::caseProvenance(scene, scenes::ShadingMode::phong, renderer).find("raster.mutation"), nullptr);
}

TEST(EngineProvenance, TheSceneHashIsOfTheFilesBytesAndChangesWithThem) {
    TempDir dir("scene-provenance");
    std::string text = test_support::readWholeFile(quad);
    const std::string path = dir.write("quad.scene", text);
    const image::Provenance before = verify::sceneProvenance(path);
    EXPECT_EQ(*before.find("scene.file"), path);
    EXPECT_EQ(*before.find("scene.sha256"), sha256sumOf(dir, text));
    dir.write("quad.scene", text + "# one more comment\n");
    const image::Provenance after = verify::sceneProvenance(path);
    EXPECT_NE(*after.find("scene.sha256"), *before.find("scene.sha256"));
    EXPECT_EQ(*after.find("scene.sha256"), sha256sumOf(dir, text + "# one more comment\n"));
    EXPECT_EQ(verify::sceneProvenance(dir.file("missing.scene")).find("scene.sha256")->rfind("unavailable: ", 0), 0u);
}

}  // namespace
