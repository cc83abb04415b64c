// verify/memory_budget.h: the estimate of what a command holds, against the frames and
// render targets the pipeline really holds, and the refusal's line.
#include <algorithm>
#include <cstddef>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "image/aov.h"
#include "image/exr_io.h"
#include "image/frame.h"
#include "image/image_shape.h"
#include "image/png_io.h"
#include "raster/aov_targets.h"
#include "raster/raster_renderer.h"
#include "scenes/parser.h"
#include "verify/memory_budget.h"
#include "support/temp_dir.h"
#include "verify/verifier.h"

namespace {

using namespace shadecheck;
using test_support::TempDir;

const std::string kCatalog = std::string(SHADECHECK_SOURCE_DIR) + "/scenes/catalog/";

scenes::Scene readAt(const std::string& name, int width, int height) {
    scenes::ParseOptions options;
    options.width = width;
    options.height = height;
    return scenes::parseSceneFile(kCatalog + name, options);
}

std::vector<verify::SceneInput> batchOf(const std::vector<scenes::Scene>& scenes) {
    std::vector<verify::SceneInput> inputs;
    for (const scenes::Scene& scene : scenes) inputs.push_back({scene.sourceName, scene, ""});
    return inputs;
}

// What a frame really holds: every channel's pixels, as floats.
std::size_t frameBytes(const image::Frame& frame) {
    std::size_t bytes = 0;
    for (const std::string& name : frame.channelNames()) bytes += frame.channel(name).size() * sizeof(float);
    return bytes;
}

std::size_t termOf(const verify::MemoryEstimate& estimate, const std::string& name) {
    for (const auto& [term, bytes] : estimate.perPixel) {
        if (term == name) return bytes;
    }
    ADD_FAILURE() << "no term '" << name << "' in the estimate";
    return 0;
}

TEST(MemoryBudget, AFrameIsCountedAtTheBytesOfItsChannels) {
    const image::Frame frame = image::aov::makeRenderFrame(7, 5);
    EXPECT_EQ(verify::renderFrameBytesPerPixel() * frame.pixelCount(), frameBytes(frame));
}

// The frames verify holds at its peak (trace exact, trace M, raster M) are what the
// estimate counts, within a factor of 1 to 1.25: never fewer bytes, and the estimate
// does not count frames the run no longer holds (before, verify held every mode's trace).
TEST(MemoryBudget, VerifyFramesAreEstimatedWithinAQuarterOfWhatTheCasesHold) {
    const scenes::Scene scene = readAt("lecture/mytest3.scene", 64, 48);
    verify::VerifySettings settings;
    verify::Verifier verifier;
    std::size_t heldAtOnce = 0;
    verifier.verify(scene, settings, [&heldAtOnce](const compare::SuiteCase&, const verify::CaseFrames& frames) {
        heldAtOnce = std::max(heldAtOnce, frameBytes(frames.raster) + frameBytes(frames.trace) + frameBytes(frames.exact));
    });
    const verify::MemoryEstimate estimate = verify::estimateVerify(batchOf({scene}), settings);
    const std::size_t pixels = static_cast<std::size_t>(scene.width) * scene.height;
    const std::size_t estimated = termOf(estimate, "3 render frames") * pixels;
    EXPECT_GE(estimated, heldAtOnce);
    EXPECT_LE(static_cast<double>(estimated), 1.25 * static_cast<double>(heldAtOnce));
}

// The page shows trace exact with the effects the rasterizer cannot render beside each
// case (VerifySettings::keepEffectsFrame): a fourth frame held, counted for the page.
TEST(MemoryBudget, ThePageCountsTheFrameWithEffects) {
    const scenes::Scene scene = readAt("analytic/sphere-point-attenuation.scene", 64, 48);
    verify::VerifySettings settings;
    ASSERT_NE(scene.effects.restrictedTo(settings.tracedEffects), scene.effects) << "an hw3 scene calls for shadows";
    settings.keepEffectsFrame = true;
    verify::Verifier verifier;
    std::size_t heldAtOnce = 0;
    verifier.verify(scene, settings, [&heldAtOnce](const compare::SuiteCase&, const verify::CaseFrames& frames) {
        ASSERT_NE(nullptr, frames.withEffects);
        heldAtOnce = std::max(heldAtOnce, frameBytes(frames.raster) + frameBytes(frames.trace) + frameBytes(frames.exact) +
                                              frameBytes(*frames.withEffects));
    });
    const verify::MemoryEstimate estimate = verify::estimateVerify(batchOf({scene}), settings, {.page = true});
    const std::size_t estimated = termOf(estimate, "4 render frames") * static_cast<std::size_t>(scene.width) * scene.height;
    EXPECT_GE(estimated, heldAtOnce);
    EXPECT_LE(static_cast<double>(estimated), 1.25 * static_cast<double>(heldAtOnce));
}

TEST(MemoryBudget, TheRenderTargetsAreEveryAttachmentAndTheDepth) {
    // RGBA32F per attachment (raster/render_targets.h), a float depth, one staging RGBA.
    const std::size_t attachments = raster::aovTargets.size() * 4 * sizeof(float);
    EXPECT_GE(raster::RasterRenderer::targetBytesPerPixel(), attachments + sizeof(float));
    EXPECT_LE(raster::RasterRenderer::targetBytesPerPixel(), 2 * attachments);
}

TEST(MemoryBudget, RenderCountsItsEngineOnly) {
    const scenes::Scene scene = readAt("artifacts/missed-highlight.scene", 100, 100);
    const verify::MemoryEstimate raster = verify::estimateRender(scene, true, false);
    const verify::MemoryEstimate trace = verify::estimateRender(scene, false, false);
    EXPECT_EQ(trace.bytesPerPixel(), verify::renderFrameBytesPerPixel());
    EXPECT_EQ(raster.bytesPerPixel(),
              verify::renderFrameBytesPerPixel() + raster::RasterRenderer::targetBytesPerPixel());
    EXPECT_GT(verify::estimateRender(scene, true, true).bytesPerPixel(), raster.bytesPerPixel());
}

TEST(MemoryBudget, DrawingsThePageAndMoreScenesCostMore) {
    const scenes::Scene scene = readAt("artifacts/missed-highlight.scene", 320, 240);
    const verify::VerifySettings settings;
    const auto inputs = batchOf({scene});
    const std::size_t plain = verify::estimateVerify(inputs, settings).totalBytes();
    EXPECT_GT(verify::estimateVerify(inputs, settings, {.page = true}).totalBytes(), plain);
    // The page keeps every scene's cases; without it a batch costs its largest scene.
    const auto two = batchOf({scene, scene});
    EXPECT_EQ(verify::estimateVerify(two, settings).totalBytes(), plain);
    EXPECT_GT(verify::estimateVerify(two, settings, {.page = true}).totalBytes(),
              verify::estimateVerify(inputs, settings, {.page = true}).totalBytes());
    // mutate keeps every scene's references for the whole run.
    EXPECT_GT(verify::estimateMutate(two, settings).totalBytes(), verify::estimateMutate(inputs, settings).totalBytes());
}

TEST(MemoryBudget, TheLargestSizeThatFitsFitsAndOnePixelMoreEachWayDoesNot) {
    const scenes::Scene scene = readAt("artifacts/missed-highlight.scene", 16384, 2048);
    verify::MemoryEstimate estimate = verify::estimateVerify(batchOf({scene}), verify::VerifySettings{});
    for (std::size_t limit : {std::size_t{1} << 30, std::size_t{3} << 30, std::size_t{600} << 20}) {
        const auto fits = estimate.largestFitting(limit);
        ASSERT_TRUE(fits) << limit;
        verify::MemoryEstimate at = estimate;
        at.width = fits->first;
        at.height = fits->second;
        EXPECT_LE(at.totalBytes(), limit);
        at.width += 1;
        at.height += 1;
        EXPECT_GT(at.totalBytes(), limit) << fits->first << "x" << fits->second;
        // The aspect ratio is kept to a pixel.
        EXPECT_NEAR(static_cast<double>(fits->first) / fits->second, 8.0, 8.0 / fits->second + 1e-9);
    }
    EXPECT_FALSE(estimate.largestFitting(estimate.fixedBytes));  // nothing but the fixed part
}

TEST(MemoryBudget, ARefusalIsOneLineWithTheEstimateAndTheSizeThatFits) {
    const scenes::Scene scene = readAt("artifacts/missed-highlight.scene", 16384, 2048);
    const verify::MemoryEstimate estimate = verify::estimateVerify(batchOf({scene}), verify::VerifySettings{});
    EXPECT_NO_THROW(verify::checkMemoryBudget(estimate, estimate.totalBytes(), "test"));
    try {
        verify::checkMemoryBudget(estimate, std::size_t{1} << 30, "--memory-limit 1G");
        FAIL() << "no refusal";
    } catch (const verify::MemoryBudgetError& error) {
        const std::string line = error.what();
        const auto fits = estimate.largestFitting(std::size_t{1} << 30);
        ASSERT_TRUE(fits);
        EXPECT_EQ(line.find('\n'), std::string::npos) << line;
        EXPECT_EQ(line.rfind(scene.sourceName + ": verify needs about " + verify::formatBytes(estimate.totalBytes()) +
                                 " at 16384x2048",
                             0),
                  0u)
            << line;
        EXPECT_NE(line.find("more than the 1.0 GB of --memory-limit 1G"), std::string::npos) << line;
        EXPECT_NE(line.find("the largest size that fits is " + std::to_string(fits->first) + "x" +
                            std::to_string(fits->second)),
                  std::string::npos)
            << line;
    }
}

// compare's estimate counts the channels readImage will make, read from the header alone.
TEST(MemoryBudget, AnImagesShapeIsTheFrameItReadsAs) {
    TempDir dir("memory-budget-shape");
    image::Frame render = image::aov::makeRenderFrame(12, 7);
    const std::string exr = dir.file("render.exr");
    const std::string png = dir.file("render.png");
    image::writeExr(render, exr);
    image::writePng(render, png);
    for (const std::string& path : {exr, png}) {
        const image::Frame read = image::readImage(path);
        const auto shape = image::readImageShape(path);
        ASSERT_TRUE(shape) << path;
        EXPECT_EQ(shape->width, read.width()) << path;
        EXPECT_EQ(shape->height, read.height()) << path;
        EXPECT_EQ(shape->channels, read.channelNames().size()) << path;
        const verify::MemoryEstimate estimate = verify::estimateCompare(path, *shape, *shape, true, false, false);
        EXPECT_GE(termOf(estimate, "the two images") * read.pixelCount(), 2 * frameBytes(read)) << path;
    }
    EXPECT_FALSE(image::readImageShape(dir.write("not-an-image.png", "hello")));
    EXPECT_FALSE(image::readImageShape(dir.file("missing.exr")));
}

TEST(MemoryBudget, AvailableMemoryIsReadFromTheKernel) {
    const auto available = verify::availableMemory();
    ASSERT_TRUE(available);  // Linux: /proc/meminfo has MemAvailable since 3.14
    EXPECT_GT(*available, std::size_t{1} << 20);
}

}  // namespace
