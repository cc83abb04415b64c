// Pixel classification from coverage, object ids and primitive ids.
#include "compare/pixel_classes.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <span>
#include <string>
#include <stdexcept>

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
// pairs it takes part in: covered (0 or 1), and the objectID where covered. Where not,
// object holds any value: a pair with an uncovered pixel differs by coverage, or both
// are background, whose class no boundary mark changes; so no class reads it. [first,
// end) are the columns from the first covered pixel to one past the last (first == end:
// none), the only ones whose ids are read: a frame's background costs its coverage alone.
struct SurfaceRow {
    std::vector<std::uint8_t> covered;
    std::vector<float> object;
    std::size_t first = 0;
    std::size_t end = 0;

    explicit SurfaceRow(std::size_t width) : covered(width), object(width) {}

    void fill(const SurfacePlanes& s, std::size_t row) {
        const std::size_t width = covered.size();
        std::uint8_t* c = covered.data();
        const float* coverage = s.coverage + row;
        for (std::size_t x = 0; x < width; ++x) c[x] = coverage[x] >= 0.5f;  // NaN: uncovered
        // The covered columns' bounds, eight at a time from each end.
        auto clear = [c](std::size_t x) {
            std::uint64_t word;
            std::memcpy(&word, c + x, sizeof word);
            return word == 0;
        };
        first = 0;
        while (first + 8 <= width && clear(first)) first += 8;
        while (first < width && c[first] == 0) ++first;
        end = width;
        while (end >= first + 8 && clear(end - 8)) end -= 8;
        while (end > first && c[end - 1] == 0) --end;
        std::copy(s.object + row + first, s.object + row + end, object.data() + first);
    }
};

// out[x] = !Surfaces::sameSurface(a, b) for a = (x + da, row of `ra`), b = (x + db, row
// of `rb`), x in [0, count), from the rows' identities and the depth planes read from the
// rows' starts `depthA`, `depthB`; without branches (bitwise | and & on bools evaluate
// every operand), so that the loop vectorizes.
// The depth test counts only where a is covered, so depth is read only within a's
// covered columns (SurfaceRow's first and end).
template <bool HasDepth>
void differsRow(const SurfaceRow& ra, const float* depthA, std::size_t da, const SurfaceRow& rb, const float* depthB,
                std::size_t db, std::size_t count, std::uint8_t* out) {
    const std::uint8_t* ca = ra.covered.data() + da;
    const std::uint8_t* cb = rb.covered.data() + db;
    const float* oa = ra.object.data() + da;
    const float* ob = rb.object.data() + db;
    for (std::size_t x = 0; x < count; ++x) out[x] = (ca[x] != cb[x]) | (oa[x] != ob[x]);
    if constexpr (HasDepth) {
        const std::size_t from = std::max(ra.first, da) - da, to = std::min(std::max(ra.end, da) - da, count);
        for (std::size_t x = from; x < to; ++x) {
            const float za = depthA[da + x], zb = depthB[db + x];
            const float near = zb < za ? zb : za;  // std::min(za, zb), NaN included
            out[x] |= (ca[x] != 0) & (std::fabs(za - zb) > depthJump * near);
        }
    }
}

// One frame's rows for the band walk (classifyRows): the identities of a row and the
// next (SurfaceRow), each computed once, and the pairs of neighbours, each looked at
// once: per row the horizontal pairs, towards the next row the vertical and both
// diagonal ones. The pairs go into row buffers padded by one at each end, so that each
// pixel then ORs its pairs at fixed offsets: loops without branches. width >= 1.
class BoundaryRows {
public:
    BoundaryRows(const SurfacePlanes& planes, std::size_t width)
        : s(planes), width(width), rows{SurfaceRow(width), SurfaceRow(width)}, pairs(4 * (width + 2), 0) {}

    const SurfaceRow& row(std::size_t y) const { return rows[y % 2]; }
    void fill(std::size_t y) { rows[y % 2].fill(s, y * width); }

    // marks[x] |= 1 where (x, y) shows another surface than its left or right neighbour.
    void markAcross(std::size_t y, std::uint8_t* marks) {
        std::uint8_t* across = pad(0);  // (x, y)-(x+1, y) at across[x]
        differs(y, 0, y, 1, width - 1, across);
        across[width - 1] = 0;
        const std::uint8_t* acrossLeft = across - 1;  // [x] is across[x - 1], the leading pad at x = 0
        for (std::size_t x = 0; x < width; ++x) marks[x] |= across[x] | acrossLeft[x];
    }

    // The pairs between rows y and y + 1 (both filled): above[x] |= 1 where (x, y) shows
    // another surface than one of its three neighbours below (above may be null), below[x]
    // the same for (x, y + 1) and its three neighbours above.
    void markDown(std::size_t y, std::uint8_t* above, std::uint8_t* below) {
        std::uint8_t* down = pad(1);       // (x, y)-(x, y+1)
        std::uint8_t* downRight = pad(2);  // (x, y)-(x+1, y+1)
        std::uint8_t* downLeft = pad(3);   // (x+1, y)-(x, y+1) at downLeft[x]
        differs(y, 0, y + 1, 0, width, down);
        differs(y, 0, y + 1, 1, width - 1, downRight);
        differs(y, 1, y + 1, 0, width - 1, downLeft);
        downRight[width - 1] = downLeft[width - 1] = 0;
        const std::uint8_t* downRightLeft = downRight - 1;
        const std::uint8_t* downLeftLeft = downLeft - 1;
        if (above != nullptr) {
            for (std::size_t x = 0; x < width; ++x) above[x] |= down[x] | downRight[x] | downLeftLeft[x];
        }
        for (std::size_t x = 0; x < width; ++x) below[x] |= down[x] | downRightLeft[x] | downLeft[x];
    }

private:
    std::uint8_t* pad(std::size_t k) { return pairs.data() + k * (width + 2) + 1; }
    const float* depthRow(std::size_t y) const { return s.depth + y * width; }
    void differs(std::size_t ya, std::size_t da, std::size_t yb, std::size_t db, std::size_t count,
                 std::uint8_t* out) const {
        if (s.depth != nullptr) differsRow<true>(row(ya), depthRow(ya), da, row(yb), depthRow(yb), db, count, out);
        else differsRow<false>(row(ya), nullptr, da, row(yb), nullptr, db, count, out);
    }

    const SurfacePlanes s;
    const std::size_t width;
    SurfaceRow rows[2];
    std::vector<std::uint8_t> pairs;
};

// out[x] = the class of pixel x of a row (classifyPixelsPlain's chain of tests) from
// both frames' identities there and the row's boundary marks (either frame's, ORed).
void decideRow(const SurfaceRow& ref, const SurfaceRow& tst, const std::uint8_t* marks, std::size_t width,
               std::uint8_t* out) {
    const auto background = static_cast<std::uint8_t>(PixelClass::background);
    const auto coverage = static_cast<std::uint8_t>(PixelClass::coverage);
    const auto interior = static_cast<std::uint8_t>(PixelClass::interior);
    const auto edge = static_cast<std::uint8_t>(PixelClass::edge);
    const std::uint8_t *rc = ref.covered.data(), *tc = tst.covered.data();
    const float *ro = ref.object.data(), *to = tst.object.data();
    for (std::size_t x = 0; x < width; ++x) {
        const bool neither = (rc[x] | tc[x]) == 0;
        const bool differ = (rc[x] != tc[x]) | (ro[x] != to[x]);
        const std::uint8_t inner = marks[x] != 0 ? edge : interior;
        out[x] = neither ? background : differ ? coverage : inner;
    }
}

// The classes of rows [y0, y1) of the true-surface match, each row decided as soon as
// its marks are complete, from the identities just computed for them (so that a band
// reads each plane once). The row above the band is read too, for its pairs with row y0.
void classifyRows(const SurfacePlanes& ref, const SurfacePlanes& tst, std::size_t width, std::size_t height,
                  std::size_t y0, std::size_t y1, std::uint8_t* classes) {
    if (y0 >= y1 || width == 0) return;
    BoundaryRows frames[2] = {BoundaryRows(ref, width), BoundaryRows(tst, width)};
    std::vector<std::uint8_t> markRows(2 * width, 0);  // rows y and y + 1, by parity
    auto marksOf = [&](std::size_t y) { return markRows.data() + (y % 2) * width; };
    for (BoundaryRows& frame : frames) {
        frame.fill(y0);
        if (y0 == 0) continue;
        frame.fill(y0 - 1);
        frame.markDown(y0 - 1, nullptr, marksOf(y0));
    }
    for (std::size_t y = y0; y < y1; ++y) {
        std::uint8_t* marks = marksOf(y);
        std::uint8_t* next = marksOf(y + 1);
        std::fill(next, next + width, std::uint8_t{0});
        for (BoundaryRows& frame : frames) {
            frame.markAcross(y, marks);
            if (y + 1 == height) continue;
            frame.fill(y + 1);
            frame.markDown(y, marks, next);
        }
        decideRow(frames[0].row(y), frames[1].row(y), marks, width, classes + y * width);
    }
}

// out[i] = the class of pixel i (classifyPixelsPlain's chain of tests) for i in [begin,
// end), with `split` the surface test that tells interior from `splitClass` (the seam of
// the same-mesh match).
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

PixelClasses classifyPixelsPlain(const image::Frame& reference, const image::Frame& test, SurfaceMatch match) {
    checkClassifiable(reference, test);
    const int width = reference.width();
    const int height = reference.height();
    Surfaces ref = surfacesOf(reference);
    Surfaces tst = surfacesOf(test);
    PixelClasses classes(reference.pixelCount());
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

PixelClasses classifyPixels(const image::Frame& reference, const image::Frame& test, SurfaceMatch match,
                                       unsigned threads) {
    checkClassifiable(reference, test);
    const auto width = static_cast<std::size_t>(reference.width());
    const auto height = static_cast<std::size_t>(reference.height());
    const SurfacePlanes ref(reference);
    const SurfacePlanes tst(test);
    PixelClasses classes(reference.pixelCount(), PixelClass::interior);
    static_assert(sizeof(PixelClass) == 1);
    auto* out = reinterpret_cast<std::uint8_t*>(classes.data());
    const std::size_t n = classes.size();
    // A pixel's class depends on its own ids and its 3x3 neighbourhood alone: the frame
    // is decided in parts side by side (pixels, or bands of rows), the same classes for
    // any count.
    const std::size_t parts = std::max(threads, 1u);
    if (match == SurfaceMatch::sameMesh) {
        runTasks(parts, threads, [&](std::size_t part) {
            decideClasses(ref, tst, PixelClass::seam, part * n / parts, (part + 1) * n / parts,
                          [ref, tst](std::size_t i) { return ref.primitiveAt(i) != tst.primitiveAt(i); }, out);
        });
    } else {
        const std::size_t bands = std::min(parts, std::max<std::size_t>(height, 1));
        runTasks(bands, threads, [&](std::size_t band) {
            classifyRows(ref, tst, width, height, band * height / bands, (band + 1) * height / bands, out);
        });
    }
    return classes;
}

}  // namespace shadecheck::compare
