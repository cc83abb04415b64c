// What every artifact detector shares: its options, its input and the regions it reports.
#pragma once

#include <array>
#include <compare>
#include <cstddef>
#include <cstdint>
#include <ostream>
#include <span>
#include <string_view>
#include <vector>

#include "compare/components.h"
#include "compare/pixel_classes.h"
#include "image/frame.h"

namespace shadecheck::compare {

// Units: specular values are linear radiance, as the engines write the specular.R/G/B
// layer (the Blinn-Phong term, 0..1 for a white light on a white specular material).
struct DetectorOptions {
    // A highlight is significant where specular luminance (specularLuminance below) is
    // at least this: 0.05 is about 13 levels of 8 bits, far above the engines' 1e-4
    // implementation error and far below a real highlight's peak (near 1).
    double highlightThreshold = 0.05;
    // "Missed" means the test shows less than this fraction of the reference's specular
    // (and "smeared" the converse): half, so that an attenuated but present highlight
    // does not count.
    double highlightRatio = 0.5;
    // Faceting: the test's color step across one of its primitive boundaries exceeds
    // the reference's step across the same pixel pair by more than this (linear units,
    // max over R, G, B): 0.02, about 5 levels of 8 bits, well above Gouraud's and Phong's
    // smooth per-pixel change on our catalog's spheres, well below flat shading's jumps.
    double facetStep = 0.02;
    // A light pool is lost (or added) where the diffuse luminance differs by at least
    // this: 0.05, as highlightThreshold; Gouraud's interpolation of a smooth N.L on our
    // catalog's spheres stays below it, a pool between far-apart vertices (the lecture
    // floor, a Cornell wall) is 5 to 15 times above it. "Missed" uses highlightRatio.
    double poolThreshold = 0.05;
    // What a traced effect must change (color luminance, linear) to be a region of the
    // effects comparison: two 8-bit levels, so that rounding never makes one.
    double effectThreshold = 2.0 / 255.0;
    // Regions with fewer pixels are dropped (single-pixel noise along silhouettes).
    std::size_t minRegionPixels = 4;
};

// Throws std::invalid_argument naming the field for a NaN, infinite or out-of-range
// value: thresholds must be > 0, the ratio in (0, 1), minRegionPixels >= 1.
void validate(const DetectorOptions& options);

// Rec. 709 luminance of the specular layer, linear: Y = 0.2126 R + 0.7152 G + 0.0722 B
// (the same weights serve the diffuse layer).
inline double specularLuminance(double r, double g, double b) { return 0.2126 * r + 0.7152 * g + 0.0722 * b; }

// One frame's luminance of a layer (three planes, R, G, B), computed where it is read:
// a plane of doubles would cost 8 bytes of fresh memory per pixel, which is slower here
// than the five operations (PLATFORM_FACTS.md). Empty when the frame lacks the layer.
struct Luminance {
    std::span<const float> r, g, b;

    Luminance() = default;
    Luminance(const image::Frame& frame, const std::array<std::string_view, 3>& layer);

    bool empty() const { return r.empty(); }
    std::size_t size() const { return r.size(); }
    double operator[](std::size_t i) const { return specularLuminance(r[i], g[i], b[i]); }
};

// The largest specular luminance over the frame's covered pixels (A >= 0.5): the peak
// of its brightest highlight, 0 when it has none. The frame needs A and specular.R/G/B.
double peakSpecularLuminance(const image::Frame& frame);

struct PrimitiveId {
    int object = 0;     // objectID
    int primitive = 0;  // primID
    auto operator<=>(const PrimitiveId&) const = default;
};

// A connected set of flagged pixels (8-connected, components.h).
//   energyLost  = sum over the region of max(0, Yr - Yt)
//   energyAdded = sum over the region of max(0, Yt - Yr)
// with Yr, Yt the reference's and test's luminance of the detector's term (specular for
// highlights and faceting, diffuse for light pools, the color for effects): radiance
// summed over pixels, i.e. the brightness the test failed to show or showed extra. The
// peaks are of the same term (their names date from the highlight detectors).
struct Region {
    int minX = 0, minY = 0, maxX = 0, maxY = 0;  // bounding box, inclusive
    std::size_t pixels = 0;
    double peakReferenceSpecular = 0.0;  // max of Yr over the region
    double peakTestSpecular = 0.0;       // max of Yt over the region
    double energyLost = 0.0;
    double energyAdded = 0.0;
    // Distinct (objectID, primID) of covered pixels of the region in either frame, sorted.
    std::vector<PrimitiveId> primitives;
};

struct DetectorResult {
    std::vector<Region> regions;  // in scan order of each region's first pixel
    // Totals over the reported regions.
    std::size_t pixels = 0;
    double energyLost = 0.0;
    double energyAdded = 0.0;
    // Components below minRegionPixels, not reported.
    std::size_t ignoredRegions = 0;
    std::size_t ignoredPixels = 0;

    std::size_t count() const { return regions.size(); }
};

std::ostream& operator<<(std::ostream& out, const Region& region);

// Each row's stretch (components.h) of eligible pixels (DetectorInput::eligible), from
// the classes, top to bottom.
std::vector<RowStretch> eligibleStretches(std::span<const PixelClass> classes, int width, int height);

// The frames plus what every detector needs of them, computed once. It refers to the
// frames and the classes: they must outlive it.
struct DetectorInput {
    const image::Frame& reference;
    const image::Frame& test;
    std::span<const PixelClass> classes;
    Luminance referenceSpecular;  // Yr per pixel
    Luminance testSpecular;       // Yt per pixel
    Luminance referenceDiffuse;   // diffuse luminance per pixel; empty without the layer in both frames
    Luminance testDiffuse;
    // eligibleStretches of the classes. The detectors' masks are made and walked there
    // only, being 0 elsewhere: a frame's background, often most of it, is never read.
    // wholeRows gives the same regions (the plain walk the tests hold them to).
    std::vector<RowStretch> eligibleRows;

    // Interior or edge: covered by the same object in both frames. Detectors look only
    // there; coverage differences are the coverage class's business.
    bool eligible(std::size_t i) const { return eligibleClass(classes[i]); }

    // The same test of one class, without branches (| evaluates every operand), for the
    // mask loops that the compiler vectorizes.
    static bool eligibleClass(PixelClass c) {
        return (c == PixelClass::interior) | (c == PixelClass::edge) | (c == PixelClass::seam);
    }
};

// Both frames can be classified (canClassify) and carry R, G, B and specular.R/G/B.
bool canDetect(const image::Frame& reference, const image::Frame& test);

// Throws std::invalid_argument unless canDetect holds, the frames have the same size
// and classes has one entry per pixel.
DetectorInput makeDetectorInput(const image::Frame& reference, const image::Frame& test,
                                std::span<const PixelClass> classes);

// The regions of a row-major mask of flagged pixels, their peaks and energies measured
// on `reference` and `test` (one luminance per pixel; the specular planes by default).
// Its set pixels lie within input.eligibleRows (a detector flags eligible pixels only),
// the only stretches read; a mask set elsewhere needs an input of wholeRows.
DetectorResult regionsOf(std::span<const std::uint8_t> mask, const DetectorInput& input,
                         const DetectorOptions& options);
DetectorResult regionsOf(std::span<const std::uint8_t> mask, const DetectorInput& input,
                         const DetectorOptions& options, const Luminance& reference, const Luminance& test);
// The same for a mask that is the union of some of `components` (kept[label] nonzero),
// without labelling it again: its components are exactly those, in the same order.
DetectorResult regionsOf(const Components& components, std::span<const std::uint8_t> kept,
                         const DetectorInput& input, const DetectorOptions& options, const Luminance& reference,
                         const Luminance& test);
// The same for components labelled from `mask` (its set pixels are the labelled ones,
// within input.eligibleRows), which the walk reads instead of the labels.
DetectorResult regionsOf(const Components& components, std::span<const std::uint8_t> kept,
                         std::span<const std::uint8_t> mask, const DetectorInput& input, const DetectorOptions& options,
                         const Luminance& reference, const Luminance& test);
// The regions of pixels already grouped: groups.labels[i] is pixel i's region (-1 for
// none), the regions numbered in scan order of their first pixel (as connectedComponents
// numbers its components); a region need not be connected.
DetectorResult regionsOf(const Components& groups, const DetectorInput& input, const DetectorOptions& options,
                         const Luminance& reference, const Luminance& test);

}  // namespace shadecheck::compare
