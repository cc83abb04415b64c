// What a command will hold in memory at its peak, estimated from its scenes and options
// before any work, and the check that refuses work that cannot fit (issue 14; README,
// "Exit codes").
#pragma once

#include <cstddef>
#include <functional>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "image/image_shape.h"
#include "scenes/scene.h"
#include "verify/scene_reading.h"
#include "verify/verifier.h"

namespace shadecheck::verify {

// A command's peak: what grows with the image (bytes per pixel, each part named for the
// message) and what does not (meshes, the BVH, the process and its libraries).
struct MemoryEstimate {
    std::string subject;  // what it is for: the scene (the largest of a batch) or image
    int width = 0;
    int height = 0;
    std::vector<std::pair<std::string, std::size_t>> perPixel;  // {"3 render frames", 264}, ...
    std::size_t fixedBytes = 0;
    std::string sizeOption = "--size";  // what sets the size; empty: nothing (compare's files)

    std::size_t bytesPerPixel() const;
    std::size_t totalBytes() const;  // fixedBytes + bytesPerPixel * width * height
    // The largest width x height of the same aspect ratio whose total is at most limit;
    // nullopt when not even 1x1 fits.
    std::optional<std::pair<int, int>> largestFitting(std::size_t limit) const;
};

// What the process holds whatever the image: code, the GL driver and Embree with their
// heaps, the first GL programs. Measured: `shadecheck verify` of an 8x8 scene peaks at
// about 150 MB resident.
inline constexpr std::size_t processBytes = std::size_t{256} << 20;

// Bytes of one render frame per pixel (image/aov.h's channels, float each).
std::size_t renderFrameBytesPerPixel();

// render: one frame of one engine, and its PNG when asked for.
MemoryEstimate estimateRender(const scenes::Scene& scene, bool raster, bool png);

// The pictures verify draws of each case (verify_run.h's CaseDrawings).
struct DrawnOutputs {
    bool heatmap = false;
    bool diff = false;
    bool page = false;  // the HTML page, which keeps every case's frames encoded
};

// verify (and report) of a batch: the scenes run one after another, each holding trace
// exact, one mode's trace and its raster frame, the GL render targets and one
// comparison's working memory (Verifier); the page, when drawn, keeps every case.
// The estimate is that of the scene with the largest total; a batch without a scene
// read is the process alone.
// command names it in the message: "verify", or "report", which is verify with its page.
MemoryEstimate estimateVerify(const std::vector<SceneInput>& inputs, const VerifySettings& settings,
                              const DrawnOutputs& drawn = {}, const std::string& command = "verify");

// mutate: every scene's references (trace exact and each mode) held for the whole run,
// and each mode's unmutated color, plus one case's frames at a time.
MemoryEstimate estimateMutate(const std::vector<SceneInput>& inputs, const VerifySettings& settings);

// sweep and the highlight law: every level's scene is held, one level's frames at a
// time (trace exact, a raster and a trace frame) with the BVH of that level.
MemoryEstimate estimateSweep(const std::vector<scenes::Scene>& levels);

// compare: both images as read (the larger's size), a comparison's working memory when
// it explains (pixel classes and detectors), the heat map or diff drawn.
MemoryEstimate estimateCompare(const std::string& subject, const image::ImageShape& reference,
                               const image::ImageShape& test, bool explain, bool heatmap, bool diff);

// What a pipeline that parses its own scenes calls before it renders (sweep.h).
using MemoryCheck = std::function<void(const MemoryEstimate&)>;

// A command that would hold more than it may: its one line, and exit 4 (cli/main.cpp).
class MemoryBudgetError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// The memory a command may use: MemAvailable of /proc/meminfo (what the kernel can
// give without swapping), nullopt where it cannot be read.
std::optional<std::size_t> availableMemory();

// Throws MemoryBudgetError when the estimate exceeds limit: "SUBJECT: needs about 15.1
// GB at 16384x2048 (264 B/pixel for 3 render frames, ...), more than the 4.0 GB LIMIT;
// the largest size that fits is 5792x724". limitSource names where the limit came
// from ("--memory-limit", "MemAvailable").
void checkMemoryBudget(const MemoryEstimate& estimate, std::size_t limit, const std::string& limitSource);

// "15.1 GB", "512 MB": bytes in the units --memory-limit takes (powers of 1024).
std::string formatBytes(std::size_t bytes);

}  // namespace shadecheck::verify
