// Error beyond what the picture's own slope explains: at a pixel where the two frames
// evaluate the same surface at points a fraction of a pixel apart, or on either side of
// a shared edge, the difference may be as large as the reference's step to its
// neighbours times that fraction; only what exceeds it is the formula's error.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <span>
#include <vector>

#include "compare/error_stats.h"
#include "compare/pixel_buffer.h"
#include "compare/pixel_classes.h"
#include "image/frame.h"

namespace shadecheck::compare {

// The fraction of the reference's local step a judged pixel may differ by: both engines
// evaluate the same surface at the pixel centre, but the rasterizer interpolates from
// vertices snapped to its sub-pixel grid of 1/256 px, so its point is up to half a step,
// 1/512 px, from the tracer's exact ray hit (docs/PRECISION.md, section 10: the catalog
// needs no more at any size; at 1/1024 the teapot's patch seams at 240x180 fail).
inline constexpr double interiorSlopeFraction = 1.0 / 512.0;
// A seam pixel's centre lies on a shared edge and each engine took another side. Where
// the mesh's shading is continuous across the edge (the frames' normals N agree there
// to within continuousNormal, as shared vertex normals give), both sides evaluate the
// same values at the same point, so a seam is judged as interior is; where it is not
// (face normals, flat shading) either side is right and the seam is not judged.
inline constexpr double continuousNormal = 1e-3;  // largest |N_test - N_ref| component

// For each judged pixel of class `of`, e - f * g - a with e its error (max over the
// compared channels of |t - r|), g the reference's largest step to an 8-neighbour that
// is on a surface in both frames (not background or coverage), f =
// interiorSlopeFraction, a the pixel's own allowance (specularAllowance; 0 when empty);
// the largest over the class, or 0 when nothing exceeds; nullopt when no pixel is judged
// or one holds a non-finite value. judged: empty for every pixel of the class, else a mask.
std::optional<double> largestExcess(const ChannelPlanes& planes, std::span<const PixelClass> classes, PixelClass of,
                                    std::span<const std::uint8_t> judged = {},
                                    std::span<const float> allowance = {});

// largestExcess computed the plain way, every judged pixel's step taken: the reference
// the tests hold largestExcess to, bit for bit.
std::optional<double> largestExcessPlain(const ChannelPlanes& planes, std::span<const PixelClass> classes,
                                         PixelClass of, std::span<const std::uint8_t> judged = {},
                                         std::span<const float> allowance = {});

// Per pixel, relativeError times the reference's specular term (the largest of its
// specular.R, .G, .B): what a term computed to that relative precision may be off by.
// Empty when relativeError is 0 or the reference has no specular layer.
std::vector<float> specularAllowance(const image::Frame& reference, double relativeError);

// The same allowance computed where it is read, the same floats as specularAllowance's
// (a plane of them would cost fresh memory, slower here than the arithmetic).
struct SpecularAllowance {
    std::span<const float> r, g, b;  // empty: no allowance
    double relativeError = 0.0;

    SpecularAllowance(const image::Frame& reference, double relativeError);
    bool empty() const { return r.empty(); }
    // Without branches (std::max({r, g, b}) and isfinite && > 0 written out), so that the
    // loops reading it vectorize.
    float operator[](std::size_t i) const {
        const double term = std::max(std::max(r[i], g[i]), b[i]);
        const float own = static_cast<float>(relativeError * term);
        return (term > 0.0) & (term <= std::numeric_limits<double>::max()) ? own : 0.0f;
    }
};

// largestExcess with the allowance computed in place.
std::optional<double> largestExcess(const ChannelPlanes& planes, std::span<const PixelClass> classes, PixelClass of,
                                    std::span<const std::uint8_t> judged, const SpecularAllowance& allowance);

// The seam pixels whose shading is continuous across their edge: both frames carry N
// and agree on it to within continuousNormal. Empty without N in both frames, and for
// flat shading (metadata image::aov::shadingKey "flat"), which is never continuous.
PixelBuffer<std::uint8_t> continuousSeams(const image::Frame& reference, const image::Frame& test,
                                          std::span<const PixelClass> classes);

}  // namespace shadecheck::compare
