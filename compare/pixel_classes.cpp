// Pixel classification from coverage, object ids and primitive ids.
#include "compare/pixel_classes.h"

#include <algorithm>
#include <cmath>
#include <span>
#include <string>
#include <stdexcept>

#include "compare/pixel_buffer.h"
#include "compare/tasks.h"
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

void checkClassifiable(const image::Frame& reference, const image::Frame& test) {
    if (reference.width() != test.width() || reference.height() != test.height()) {
        throw std::invalid_argument("classifyPixels: frames differ in size");
    }
    if (!canClassify(reference, test)) {
        throw std::invalid_argument("classifyPixels: both frames need A, objectID and primID");
    }
}

// One frame's id planes read in place: what Surfaces holds, without its copies (fresh
// memory is slow here, PLATFORM_FACTS.md: the copies cost more than the classification).
struct SurfacePlanes {
    const float* coverage;
    const float* object;
    const float* primitive;
    const float* depth;  // nullptr: the frame has no Z

    explicit SurfacePlanes(const image::Frame& frame)
        : coverage(frame.channel(image::aov::coverage).data()),
          object(frame.channel(image::aov::objectId).data()),
          primitive(frame.channel(image::aov::primitiveId).data()),
          depth(frame.hasChannel(image::aov::depth) ? frame.channel(image::aov::depth).data() : nullptr) {}

    // The ids are loaded whatever the coverage, so that the selects need no branch.
    bool covered(std::size_t i) const { return coverage[i] >= 0.5f; }  // NaN: uncovered
    float objectAt(std::size_t i) const {
        const float id = object[i];
        return covered(i) ? id : image::aov::noId;
    }
    float primitiveAt(std::size_t i) const {
        const float id = primitive[i];
        return covered(i) ? id : image::aov::noId;
    }
};

// One row's surface identity, computed once per pixel rather than in each of the eight
// pairs it takes part in: covered (0 or 1) and objectAt.
struct SurfaceRow {
    std::vector<std::uint8_t> covered;
    std::vector<float> object;

    explicit SurfaceRow(std::size_t width) : covered(width), object(width) {}

    void fill(const SurfacePlanes& s, std::size_t row) {
        const std::size_t width = covered.size();
        std::uint8_t* c = covered.data();
        float* o = object.data();
        const float* coverage = s.coverage + row;
        const float* id = s.object + row;
        for (std::size_t x = 0; x < width; ++x) {
            const bool on = coverage[x] >= 0.5f;  // NaN: uncovered
            const float v = id[x];                // loaded whatever the coverage: a select, no branch
            c[x] = on;
            o[x] = on ? v : image::aov::noId;
        }
    }
};

// out[x] = !Surfaces::sameSurface(a, b) for a = (x + da, row of `ra`), b = (x + db, row
// of `rb`), x in [0, count), from the rows' identities and the depth planes read from the
// rows' starts `depthA`, `depthB`; without branches (bitwise | and & on bools evaluate
// every operand), so that the loop vectorizes.
template <bool HasDepth>
void differsRow(const SurfaceRow& ra, const float* depthA, std::size_t da, const SurfaceRow& rb, const float* depthB,
                std::size_t db, std::size_t count, std::uint8_t* out) {
    const std::uint8_t* ca = ra.covered.data() + da;
    const std::uint8_t* cb = rb.covered.data() + db;
    const float* oa = ra.object.data() + da;
    const float* ob = rb.object.data() + db;
    for (std::size_t x = 0; x < count; ++x) {
        bool result = (ca[x] != cb[x]) | (oa[x] != ob[x]);
        if constexpr (HasDepth) {
            const float za = depthA[da + x], zb = depthB[db + x];
            const float near = zb < za ? zb : za;  // std::min(za, zb), NaN included
            result |= (ca[x] != 0) & (std::fabs(za - zb) > depthJump * near);
        }
        out[x] = result;
    }
}

// mark[i] |= 1 for every pixel with an 8-neighbour that shows another surface
// (onBoundary), from the pairs of neighbours, each looked at once: per row the
// horizontal pairs, and towards the next row the vertical and both diagonal ones. The
// pairs go into row buffers padded by one at each end, so that each pixel then ORs its
// pairs at fixed offsets: loops without branches. Each row's identities are computed
// once (SurfaceRow), for it and for the row above.
template <bool HasDepth>
void markBoundaries(const SurfacePlanes& s, std::size_t width, std::size_t height, std::uint8_t* mark) {
    std::vector<std::uint8_t> pairs(4 * (width + 2), 0);
    std::uint8_t* across = pairs.data() + 1;                // (x, y)-(x+1, y) at across[x]
    std::uint8_t* down = across + (width + 2);              // (x, y)-(x, y+1)
    std::uint8_t* downRight = down + (width + 2);           // (x, y)-(x+1, y+1)
    std::uint8_t* downLeft = downRight + (width + 2);       // (x+1, y)-(x, y+1) at downLeft[x]
    // The same rows read one to the left ([x] is the row's [x - 1], its leading pad at
    // x = 0): pointers one back, as an index x - 1 would wrap around at x = 0.
    const std::uint8_t* acrossLeft = across - 1;
    const std::uint8_t* downRightLeft = downRight - 1;
    const std::uint8_t* downLeftLeft = downLeft - 1;
    SurfaceRow rows[2] = {SurfaceRow(width), SurfaceRow(width)};
    const float* noDepth = nullptr;
    auto depthRow = [&](std::size_t row) { return HasDepth ? s.depth + row : noDepth; };
    if (height == 0) return;
    rows[0].fill(s, 0);
    for (std::size_t y = 0; y < height; ++y) {
        const std::size_t row = y * width;
        const SurfaceRow& here = rows[y % 2];
        SurfaceRow& nextRow = rows[(y + 1) % 2];
        if (width > 0) differsRow<HasDepth>(here, depthRow(row), 0, here, depthRow(row), 1, width - 1, across);
        across[width - 1] = 0;
        std::uint8_t* marks = mark + row;
        for (std::size_t x = 0; x < width; ++x) marks[x] |= across[x] | acrossLeft[x];
        if (y + 1 == height) break;
        const std::size_t below = row + width;
        nextRow.fill(s, below);
        differsRow<HasDepth>(here, depthRow(row), 0, nextRow, depthRow(below), 0, width, down);
        if (width > 0) {
            differsRow<HasDepth>(here, depthRow(row), 0, nextRow, depthRow(below), 1, width - 1, downRight);
            differsRow<HasDepth>(here, depthRow(row), 1, nextRow, depthRow(below), 0, width - 1, downLeft);
        }
        downRight[width - 1] = downLeft[width - 1] = 0;
        std::uint8_t* next = mark + below;
        for (std::size_t x = 0; x < width; ++x) {
            marks[x] |= down[x] | downRight[x] | downLeftLeft[x];
            next[x] |= down[x] | downRightLeft[x] | downLeft[x];
        }
    }
}

// out[i] = the class of pixel i (classifyPixelsPlain's chain of tests) for i in [begin,
// end), with `split` the surface test that tells interior from `splitClass` (seam or
// edge). out may hold what split reads at i.
template <typename Split>
void decideClasses(const SurfacePlanes& refPlanes, const SurfacePlanes& testPlanes, PixelClass splitClass,
                   std::size_t begin, std::size_t end, Split split, std::uint8_t* out) {
    // Copies (and a split holding copies): a byte store may alias a referenced object's
    // pointers, which would be loaded again for every pixel and keep the loop scalar.
    const SurfacePlanes ref = refPlanes;
    const SurfacePlanes tst = testPlanes;
    const auto background = static_cast<std::uint8_t>(PixelClass::background);
    const auto coverage = static_cast<std::uint8_t>(PixelClass::coverage);
    const auto interior = static_cast<std::uint8_t>(PixelClass::interior);
    const auto other = static_cast<std::uint8_t>(splitClass);
    for (std::size_t i = begin; i < end; ++i) {
        const bool refCovered = ref.covered(i);
        const bool testCovered = tst.covered(i);
        const bool neither = !refCovered & !testCovered;
        const bool differ = (refCovered != testCovered) | (ref.objectAt(i) != tst.objectAt(i));
        const std::uint8_t inner = split(i) ? other : interior;
        out[i] = neither ? background : differ ? coverage : inner;
    }
}

void markBoundaries(const SurfacePlanes& s, std::size_t width, std::size_t height, std::uint8_t* mark) {
    if (s.depth != nullptr) markBoundaries<true>(s, width, height, mark);
    else markBoundaries<false>(s, width, height, mark);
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

std::vector<PixelClass> classifyPixelsPlain(const image::Frame& reference, const image::Frame& test, SurfaceMatch match) {
    checkClassifiable(reference, test);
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

std::vector<PixelClass> classifyPixels(const image::Frame& reference, const image::Frame& test, SurfaceMatch match,
                                       unsigned threads) {
    checkClassifiable(reference, test);
    const auto width = static_cast<std::size_t>(reference.width());
    const auto height = static_cast<std::size_t>(reference.height());
    const SurfacePlanes ref(reference);
    const SurfacePlanes tst(test);
    // The classes' own memory holds the boundary marks first (trueSurface only).
    std::vector<PixelClass> classes(reference.pixelCount(), PixelClass::interior);
    static_assert(sizeof(PixelClass) == 1 && static_cast<int>(PixelClass::interior) == 0);
    auto* mark = reinterpret_cast<std::uint8_t*>(classes.data());
    const std::size_t n = classes.size();
    // A pixel's class depends on its own ids and marks alone: the frame is decided in
    // `threads` parts side by side, the same classes for any count.
    const std::size_t parts = std::max(threads, 1u);
    auto decide = [&](PixelClass splitClass, auto split) {
        runTasks(parts, threads, [&](std::size_t part) {
            decideClasses(ref, tst, splitClass, part * n / parts, (part + 1) * n / parts, split, mark);
        });
    };
    if (match == SurfaceMatch::sameMesh) {
        decide(PixelClass::seam, [ref, tst](std::size_t i) { return ref.primitiveAt(i) != tst.primitiveAt(i); });
    } else if (threads >= 2) {
        // Each frame's boundaries on a thread of its own, the test's in a mask of its own,
        // which the decision reads beside the reference's.
        PixelBuffer<std::uint8_t> testMark(n, 0);
        runTasks(2, 2, [&](std::size_t frame) {
            if (frame == 0) markBoundaries(ref, width, height, mark);
            else markBoundaries(tst, width, height, testMark.data());
        });
        decide(PixelClass::edge, [mark, other = testMark.data()](std::size_t i) { return (mark[i] | other[i]) != 0; });
    } else {
        markBoundaries(ref, width, height, mark);
        markBoundaries(tst, width, height, mark);
        decide(PixelClass::edge, [mark](std::size_t i) { return mark[i] != 0; });
    }
    return classes;
}

}  // namespace shadecheck::compare
