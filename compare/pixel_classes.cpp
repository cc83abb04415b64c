// Pixel classification from coverage, object ids and primitive ids.
#include "compare/pixel_classes.h"

#include <algorithm>
#include <cmath>
#include <span>
#include <string>
#include <stdexcept>

#include "image/aov.h"

namespace shadecheck::compare {

namespace {

// One frame's surface identity per pixel: background is (-1, -1) whatever the id
// channels hold, so that a renderer writing ids under A = 0 does not invent edges.
struct Surfaces {
    std::vector<std::uint8_t> covered;
    std::vector<float> object;
    std::vector<float> primitive;
    std::span<const float> depth;  // empty: the frame has no Z

    // The same object's surface, continuous in depth, at both pixels.
    bool sameSurface(std::size_t a, std::size_t b) const {
        if (covered[a] != covered[b] || object[a] != object[b]) return false;
        if (!covered[a] || depth.empty()) return true;
        const float near = std::min(depth[a], depth[b]);
        return !(std::fabs(depth[a] - depth[b]) > depthJump * near);
    }
};

Surfaces surfacesOf(const image::Frame& frame) {
    std::span<const float> a = frame.channel(image::aov::coverage);
    std::span<const float> object = frame.channel(image::aov::objectId);
    std::span<const float> primitive = frame.channel(image::aov::primitiveId);
    Surfaces s;
    if (frame.hasChannel(image::aov::depth)) s.depth = frame.channel(image::aov::depth);
    s.covered.resize(a.size());
    s.object.resize(a.size());
    s.primitive.resize(a.size());
    for (std::size_t i = 0; i < a.size(); ++i) {
        bool covered = a[i] >= 0.5f;  // NaN counts as uncovered
        s.covered[i] = covered;
        s.object[i] = covered ? object[i] : image::aov::noId;
        s.primitive[i] = covered ? primitive[i] : image::aov::noId;
    }
    return s;
}

// Some in-image 8-neighbour of (x, y) shows another surface (object, coverage or a
// depth discontinuity).
bool onBoundary(const Surfaces& s, int x, int y, int width, int height) {
    std::size_t i = static_cast<std::size_t>(y) * width + x;
    for (int dy = -1; dy <= 1; ++dy) {
        int ny = y + dy;
        if (ny < 0 || ny >= height) continue;
        for (int dx = -1; dx <= 1; ++dx) {
            int nx = x + dx;
            if ((dx == 0 && dy == 0) || nx < 0 || nx >= width) continue;
            if (!s.sameSurface(i, static_cast<std::size_t>(ny) * width + nx)) return true;
        }
    }
    return false;
}

}  // namespace

std::string_view toString(PixelClass pixelClass) {
    switch (pixelClass) {
    case PixelClass::interior: return "interior";
    case PixelClass::edge: return "edge";
    case PixelClass::coverage: return "coverage";
    case PixelClass::background: return "background";
    case PixelClass::seam: return "seam";
    }
    return "?";
}

bool canClassify(const image::Frame& reference, const image::Frame& test) {
    for (const image::Frame* frame : {&reference, &test}) {
        for (std::string_view name :
             {image::aov::coverage, image::aov::objectId, image::aov::primitiveId}) {
            if (!frame->hasChannel(name)) return false;
        }
    }
    return true;
}

SurfaceMatch surfaceMatchOf(const image::Frame& reference, const image::Frame& test) {
    auto isExact = [](const image::Frame& frame) {
        auto found = frame.metadata().find(std::string(image::aov::shadingKey));
        return found != frame.metadata().end() && found->second == "exact";
    };
    return isExact(reference) != isExact(test) ? SurfaceMatch::trueSurface : SurfaceMatch::sameMesh;
}

std::vector<PixelClass> classifyPixels(const image::Frame& reference, const image::Frame& test, SurfaceMatch match) {
    if (reference.width() != test.width() || reference.height() != test.height()) {
        throw std::invalid_argument("classifyPixels: frames differ in size");
    }
    if (!canClassify(reference, test)) {
        throw std::invalid_argument("classifyPixels: both frames need A, objectID and primID");
    }
    const int width = reference.width();
    const int height = reference.height();
    Surfaces ref = surfacesOf(reference);
    Surfaces tst = surfacesOf(test);
    std::vector<PixelClass> classes(reference.pixelCount());
    for (int y = 0; y < height; ++y) {
        for (int x = 0; x < width; ++x) {
            std::size_t i = static_cast<std::size_t>(y) * width + x;
            PixelClass c;
            if (!ref.covered[i] && !tst.covered[i]) {
                c = PixelClass::background;
            } else if (ref.covered[i] != tst.covered[i] || ref.object[i] != tst.object[i]) {
                c = PixelClass::coverage;
            } else if (match == SurfaceMatch::sameMesh) {
                c = ref.primitive[i] == tst.primitive[i] ? PixelClass::interior : PixelClass::seam;
            } else if (onBoundary(ref, x, y, width, height) || onBoundary(tst, x, y, width, height)) {
                c = PixelClass::edge;
            } else {
                c = PixelClass::interior;
            }
            classes[i] = c;
        }
    }
    return classes;
}

}  // namespace shadecheck::compare
