#include "verify/memory_budget.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "compare/compare.h"
#include "image/aov.h"
#include "raster/raster_renderer.h"
#include "raytrace/tracer.h"
#include "report/diff_frame.h"
#include "report/heatmap.h"
#include "report/html_report.h"

namespace shadecheck::verify {

namespace {

std::size_t pixelsOf(const scenes::Scene& scene) {
    return static_cast<std::size_t>(scene.width) * static_cast<std::size_t>(scene.height);
}

// The scene's own meshes, as parsed (scenes::Mesh: position, normal, triangle).
std::size_t sceneBytes(const scenes::Scene& scene) {
    std::size_t bytes = 0;
    for (const scenes::Object& object : scene.objects) {
        bytes += object.mesh.positions.size() * 2 * sizeof(glm::vec3) + object.mesh.triangles.size() * sizeof(glm::uvec3);
    }
    return bytes;
}

MemoryEstimate estimateFor(const scenes::Scene& scene, std::string command) {
    MemoryEstimate estimate;
    estimate.subject = scene.sourceName + ": " + std::move(command);
    estimate.width = scene.width;
    estimate.height = scene.height;
    estimate.fixedBytes = processBytes + sceneBytes(scene);
    return estimate;
}

// A command with nothing to render (a batch without a scene read).
MemoryEstimate processAlone(std::string command) {
    MemoryEstimate estimate;
    estimate.subject = std::move(command);
    estimate.width = 1;
    estimate.height = 1;
    estimate.fixedBytes = processBytes;
    return estimate;
}

std::string frames(int count) { return std::to_string(count) + (count == 1 ? " render frame" : " render frames"); }

// One case of verify at its peak, per pixel: trace exact, trace M and raster M with the
// GL render targets, and the larger of two comparisons' working memory (a case's two run
// at once) and a drawing's (drawings run once the comparisons are done); every
// comparison of the scene keeps its class bytes until the scene is done. Before the
// modes, the effects comparison holds
// two frames and a comparison: never more. The page keeps the frame with every effect
// (trace exact with effects left out of the others) through the scene, to show it.
void addVerifyCase(MemoryEstimate& estimate, std::size_t comparisons, const DrawnOutputs& drawn, bool effectsLeftOut) {
    const std::size_t frame = renderFrameBytesPerPixel();
    const int held = drawn.page && effectsLeftOut ? 4 : 3;
    estimate.perPixel.emplace_back(frames(held), static_cast<std::size_t>(held) * frame);
    estimate.perPixel.emplace_back("GL render targets", raster::RasterRenderer::targetBytesPerPixel());
    std::size_t drawing = 0;
    if (drawn.heatmap) drawing = std::max(drawing, report::heatmapBytesPerPixel);
    if (drawn.diff) drawing = std::max(drawing, report::diffBytesPerPixel(image::aov::color.size()));
    if (drawn.page) drawing = std::max(drawing, report::HtmlReport::encodingBytesPerPixel);
    const std::size_t comparing = 2 * compare::workingBytesPerPixel(true);
    estimate.perPixel.emplace_back(drawing > comparing ? "drawing" : "two comparisons", std::max(comparing, drawing));
    estimate.perPixel.emplace_back("pixel classes", comparisons * compare::resultBytesPerPixel);
}

std::size_t modeCount(const VerifySettings& settings) { return settings.modes.size(); }

std::size_t comparisonsPerCase(const scenes::Scene& scene, const VerifySettings& settings) {
    return scene.effects.restrictedTo(settings.tracedEffects) != scene.effects ? 3 : 2;
}

}  // namespace

std::size_t MemoryEstimate::bytesPerPixel() const {
    std::size_t sum = 0;
    for (const auto& [name, bytes] : perPixel) sum += bytes;
    return sum;
}

std::size_t MemoryEstimate::totalBytes() const {
    return fixedBytes + bytesPerPixel() * static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
}

std::optional<std::pair<int, int>> MemoryEstimate::largestFitting(std::size_t limit) const {
    const std::size_t perPixelBytes = std::max<std::size_t>(bytesPerPixel(), 1);
    if (limit < fixedBytes + perPixelBytes || width < 1 || height < 1) return std::nullopt;
    const double pixels = static_cast<double>(limit - fixedBytes) / static_cast<double>(perPixelBytes);
    const double scale = std::sqrt(pixels / (static_cast<double>(width) * height));
    int w = std::clamp(static_cast<int>(width * scale), 1, width);
    int h = std::clamp(static_cast<int>(height * scale), 1, height);
    // Rounding to whole pixels can leave the product just over: step down until it fits.
    auto total = [&](int x, int y) { return fixedBytes + perPixelBytes * static_cast<std::size_t>(x) * y; };
    while (total(w, h) > limit && (w > 1 || h > 1)) {
        if (w * static_cast<long long>(height) >= h * static_cast<long long>(width) && w > 1) {
            --w;
        } else {
            --h;
        }
    }
    return std::pair{w, h};
}

std::size_t renderFrameBytesPerPixel() { return image::aov::renderFrameBytesPerPixel; }

MemoryEstimate estimateRender(const scenes::Scene& scene, bool raster, bool png) {
    MemoryEstimate estimate = estimateFor(scene, "render");
    estimate.perPixel.emplace_back(frames(1), renderFrameBytesPerPixel());
    if (raster) {
        estimate.perPixel.emplace_back("GL render targets", raster::RasterRenderer::targetBytesPerPixel());
        estimate.fixedBytes += raster::RasterRenderer::meshBytes(scene);
    } else {
        estimate.fixedBytes += raytrace::tracerBytes(scene);
    }
    if (png) estimate.perPixel.emplace_back("PNG", 3 + 4);  // 8-bit RGB levels, and the encoded file at most
    return estimate;
}

MemoryEstimate estimateVerify(const std::vector<SceneInput>& inputs, const VerifySettings& settings,
                              const DrawnOutputs& drawn, const std::string& command) {
    std::vector<MemoryEstimate> scenes;
    std::size_t pageBytes = 0;  // what the page keeps of every scene's cases
    for (const SceneInput& input : inputs) {
        if (!input.scene) continue;
        const scenes::Scene& scene = *input.scene;
        MemoryEstimate estimate = estimateFor(scene, command);
        const std::size_t comparisons = comparisonsPerCase(scene, settings);
        addVerifyCase(estimate, modeCount(settings) * comparisons, drawn, comparisons == 3);
        if (drawn.page) {
            const std::size_t kept = modeCount(settings) * report::HtmlReport::keptBytesPerCasePixel;
            estimate.perPixel.emplace_back("the page's cases", kept);
            pageBytes += kept * pixelsOf(scene);
        }
        estimate.fixedBytes += raster::RasterRenderer::meshBytes(scene) + raytrace::tracerBytes(scene);
        scenes.push_back(std::move(estimate));
    }
    if (scenes.empty()) return processAlone(command);
    auto largest = std::max_element(scenes.begin(), scenes.end(),
                                    [](const auto& a, const auto& b) { return a.totalBytes() < b.totalBytes(); });
    MemoryEstimate estimate = *largest;
    // The page keeps the other scenes' cases too: a fixed part of this scene's estimate.
    if (drawn.page) {
        estimate.fixedBytes += pageBytes - modeCount(settings) * report::HtmlReport::keptBytesPerCasePixel *
                                               static_cast<std::size_t>(estimate.width) * estimate.height;
    }
    return estimate;
}

MemoryEstimate estimateMutate(const std::vector<SceneInput>& inputs, const VerifySettings& settings) {
    const std::size_t frame = renderFrameBytesPerPixel();
    const std::size_t modes = modeCount(settings);
    // Held for the run: exact and each mode's trace, and each mode's unmutated color (R, G, B).
    const std::size_t keptPerPixel = (1 + modes) * frame + modes * image::aov::color.size() * sizeof(float);
    std::size_t keptBytes = 0;
    const scenes::Scene* subject = nullptr;
    std::size_t meshes = 0;
    for (const SceneInput& input : inputs) {
        if (!input.scene) continue;
        const scenes::Scene& scene = *input.scene;
        keptBytes += keptPerPixel * pixelsOf(scene);
        meshes += sceneBytes(scene);
        if (!subject || pixelsOf(scene) > pixelsOf(*subject)) subject = &scene;
    }
    if (!subject) return processAlone("mutate");
    MemoryEstimate estimate = estimateFor(*subject, "mutate");
    estimate.fixedBytes = processBytes + meshes + raster::RasterRenderer::meshBytes(*subject) +
                          raytrace::tracerBytes(*subject);
    // One case at a time: its raster frame, the GL targets, a comparison, the color compared.
    estimate.perPixel.emplace_back(frames(1), frame);
    estimate.perPixel.emplace_back("GL render targets", raster::RasterRenderer::targetBytesPerPixel());
    estimate.perPixel.emplace_back("comparison", compare::workingBytesPerPixel(true) +
                                                     comparisonsPerCase(*subject, settings) * compare::resultBytesPerPixel);
    // Every scene's references, counted at the subject's size (all scenes of a mutate run
    // share --size): rounded up so that the estimate never falls below the sum.
    const std::size_t subjectPixels = pixelsOf(*subject);
    estimate.perPixel.emplace_back("references of every scene", (keptBytes + subjectPixels - 1) / subjectPixels);
    return estimate;
}

MemoryEstimate estimateSweep(const std::vector<scenes::Scene>& levels) {
    if (levels.empty()) return processAlone("sweep");
    MemoryEstimate estimate = estimateFor(levels.front(), "sweep");
    std::size_t largestLevel = 0;
    for (std::size_t l = 0; l < levels.size(); ++l) {
        if (l > 0) estimate.fixedBytes += sceneBytes(levels[l]);
        largestLevel = std::max(largestLevel,
                                raster::RasterRenderer::meshBytes(levels[l]) + raytrace::tracerBytes(levels[l]));
    }
    estimate.fixedBytes += largestLevel;
    estimate.perPixel.emplace_back(frames(3), 3 * renderFrameBytesPerPixel());
    estimate.perPixel.emplace_back("GL render targets", raster::RasterRenderer::targetBytesPerPixel());
    estimate.perPixel.emplace_back("comparison", compare::workingBytesPerPixel(true) + compare::resultBytesPerPixel);
    return estimate;
}

MemoryEstimate estimateCompare(const std::string& subject, const image::ImageShape& reference,
                               const image::ImageShape& test, bool explain, bool heatmap, bool diff) {
    const image::ImageShape& larger =
        static_cast<long long>(reference.width) * reference.height >= static_cast<long long>(test.width) * test.height
            ? reference
            : test;
    MemoryEstimate estimate = processAlone(subject + ": compare");
    estimate.width = larger.width;
    estimate.height = larger.height;
    estimate.sizeOption.clear();  // the files' own size
    estimate.perPixel.emplace_back("the two images", (reference.channels + test.channels) * sizeof(float));
    estimate.perPixel.emplace_back("decoding", std::max(reference.decodingBytesPerPixel, test.decodingBytesPerPixel));
    std::size_t drawing = 0;
    if (heatmap) drawing = std::max(drawing, report::heatmapBytesPerPixel);
    if (diff) drawing = std::max(drawing, report::diffBytesPerPixel(std::max(reference.channels, test.channels)));
    const std::size_t working = compare::workingBytesPerPixel(explain) + (explain ? compare::resultBytesPerPixel : 0);
    estimate.perPixel.emplace_back(drawing > working ? "drawing" : "comparison", std::max(working, drawing));
    return estimate;
}

std::optional<std::size_t> availableMemory() {
    std::ifstream meminfo("/proc/meminfo");
    std::string key;
    std::size_t value = 0;
    std::string unit;
    while (meminfo >> key >> value >> unit) {
        if (key == "MemAvailable:") return value * 1024;  // the kernel writes kB, meaning KiB
    }
    return std::nullopt;
}

std::string formatBytes(std::size_t bytes) {
    char text[32];
    constexpr double mib = 1024.0 * 1024.0;
    const double gib = bytes / (1024.0 * mib);
    if (gib >= 1.0) {
        std::snprintf(text, sizeof text, "%.1f GB", gib);
    } else {
        std::snprintf(text, sizeof text, "%.0f MB", std::ceil(bytes / mib));
    }
    return text;
}

void checkMemoryBudget(const MemoryEstimate& estimate, std::size_t limit, const std::string& limitSource) {
    const std::size_t total = estimate.totalBytes();
    if (total <= limit) return;
    std::ostringstream line;
    line << estimate.subject << " needs about " << formatBytes(total) << " at " << estimate.width << "x"
         << estimate.height << " (" << estimate.bytesPerPixel() << " B per pixel:";
    const char* separator = " ";
    for (const auto& [name, bytes] : estimate.perPixel) {
        if (bytes == 0) continue;
        line << separator << name << " " << bytes;
        separator = ", ";
    }
    line << "; " << formatBytes(estimate.fixedBytes) << " besides), more than the " << formatBytes(limit) << " of "
         << limitSource << "; ";
    if (const auto fits = estimate.largestFitting(limit)) {
        line << "the largest size that fits is " << fits->first << "x" << fits->second;
        if (!estimate.sizeOption.empty()) line << " (" << estimate.sizeOption << ")";
    } else {
        line << "no size fits";
    }
    throw MemoryBudgetError(line.str());
}

}  // namespace shadecheck::verify
