#include "compare/gradient_excess.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>

#include "image/aov.h"

namespace shadecheck::compare {

namespace {

bool onSurface(PixelClass c) { return c == PixelClass::interior || c == PixelClass::edge || c == PixelClass::seam; }

// The plain path: every judged pixel's step to its neighbours. Allowance:
// std::span<const float> or SpecularAllowance, the same values either way.
template <typename Allowance>
std::optional<double> largestExcessPlainWith(const ChannelPlanes& planes, std::span<const PixelClass> classes, PixelClass of,
                                        std::span<const std::uint8_t> judged, const Allowance& allowance) {
    const double fraction = interiorSlopeFraction;
    const int width = planes.width;
    const int height = planes.height;
    std::optional<double> largest;
    for (int y = 0; y < height; ++y) {
        for (int x = 0; x < width; ++x) {
            const std::size_t i = static_cast<std::size_t>(y) * width + x;
            if (classes[i] != of || (!judged.empty() && !judged[i])) continue;
            // The neighbours on a surface, found once for every channel (maxima do not
            // depend on the order they are taken in).
            std::array<std::size_t, 8> neighbours;
            std::size_t count = 0;
            for (int dy = -1; dy <= 1; ++dy) {
                for (int dx = -1; dx <= 1; ++dx) {
                    const int nx = x + dx, ny = y + dy;
                    if ((dx == 0 && dy == 0) || nx < 0 || ny < 0 || nx >= width || ny >= height) continue;
                    const std::size_t j = static_cast<std::size_t>(ny) * width + nx;
                    if (onSurface(classes[j])) neighbours[count++] = j;
                }
            }
            double error = 0.0;
            double step = 0.0;
            for (std::size_t c = 0; c < planes.names.size(); ++c) {
                const double r = planes.reference[c][i];
                const double t = planes.test[c][i];
                if (!std::isfinite(r) || !std::isfinite(t)) return std::nullopt;
                error = std::max(error, std::fabs(t - r));
                for (std::size_t k = 0; k < count; ++k) {
                    const double neighbour = planes.reference[c][neighbours[k]];
                    if (std::isfinite(neighbour)) step = std::max(step, std::fabs(neighbour - r));
                }
            }
            const double own = allowance.empty() ? 0.0 : allowance[i];
            largest = std::max(largest.value_or(0.0), std::max(0.0, error - fraction * step - own));
        }
    }
    return largest;
}

// Pixels per stretch of largestExcessWith's sieve: a row's stretch of judged pixels is
// short where classes change (silhouettes, seams), and a stretch with none is skipped.
constexpr int sieveStretch = 64;

// The same maximum, skipping the neighbours of a pixel that cannot raise it: its excess
// (e - f g) - a is at most e - a (f g >= 0, and rounding keeps order), so where
// e - a <= the largest so far the step is not needed; and at most (e - f s) - a for the
// step s to the neighbours seen so far (s <= g), so the walk stops where that is.
// Each row goes in stretches. A stretch without a judged pixel is skipped. Otherwise
// loops without branches, which the compiler vectorizes, keep the judged pixels whose
// e - a is not <= the largest at the stretch's start (the largest only grows, so the
// others cannot raise it) or that hold a value that is not finite (which ends the walk);
// the walk then takes those in scan order, as it would every judged pixel.
template <typename Allowance>
std::optional<double> largestExcessWith(const ChannelPlanes& planes, std::span<const PixelClass> classes, PixelClass of,
                                        std::span<const std::uint8_t> judged, const Allowance& allowance) {
    const double fraction = interiorSlopeFraction;
    const int width = planes.width;
    const int height = planes.height;
    const std::size_t channels = planes.names.size();
    static_assert(sizeof(PixelClass) == 1, "the sieve reads the classes as bytes");
    const auto* classBytes = reinterpret_cast<const std::uint8_t*>(classes.data());
    const auto ofByte = static_cast<std::uint8_t>(of);
    std::array<std::uint8_t, sieveStretch> isJudged;
    std::array<std::uint8_t, sieveStretch> notFinite;
    std::array<std::uint8_t, sieveStretch> keep;
    std::array<double, sieveStretch> errors;
    std::array<double, sieveStretch> own;
    std::optional<double> largest;
    for (int y = 0; y < height; ++y) {
        for (int x0 = 0; x0 < width; x0 += sieveStretch) {
            const int count = std::min(sieveStretch, width - x0);
            const std::size_t first = static_cast<std::size_t>(y) * width + x0;
            std::uint8_t anyJudged = 0;
            if (judged.empty()) {
                for (int k = 0; k < count; ++k) anyJudged |= isJudged[k] = classBytes[first + k] == ofByte;
            } else {
                const std::uint8_t* mask = judged.data() + first;
                for (int k = 0; k < count; ++k) anyJudged |= isJudged[k] = (classBytes[first + k] == ofByte) & (mask[k] != 0);
            }
            if (!anyJudged) continue;
            if (!largest) largest = 0.0;  // as the walk's first judged pixel sets it
            // e per pixel, and whether some |t - r| is not below infinity (NaN or an
            // infinity in either frame: a difference of finite floats is finite in double).
            errors.fill(0.0);
            notFinite.fill(0);
            for (std::size_t c = 0; c < channels; ++c) {
                const float* r = planes.reference[c].data() + first;
                const float* t = planes.test[c].data() + first;
                for (int k = 0; k < count; ++k) {
                    const double d = std::fabs(static_cast<double>(t[k]) - static_cast<double>(r[k]));
                    errors[k] = d > errors[k] ? d : errors[k];
                    notFinite[k] |= !(d < std::numeric_limits<double>::infinity());
                }
            }
            if (allowance.empty()) {
                own.fill(0.0);
            } else {
                for (int k = 0; k < count; ++k) own[k] = allowance[first + static_cast<std::size_t>(k)];
            }
            const double bar = *largest;
            for (int k = 0; k < count; ++k) keep[k] = isJudged[k] & (notFinite[k] | !(errors[k] - own[k] <= bar));
            for (int k = 0; k < count; ++k) {
                if (!keep[k]) continue;
                const int x = x0 + k;
                const std::size_t i = first + static_cast<std::size_t>(k);
                if (notFinite[k]) return std::nullopt;
                const double error = errors[k];  // the sieve's e: the same maxima of the same d
                const double ownHere = own[k];
                const double sofar = *largest;
                if (!(error - ownHere > sofar)) continue;
                // The step so far only grows, so the bound (e - f step) - a only falls: once it
                // is <= the largest so far, the remaining neighbours cannot matter.
                double step = 0.0;
                bool raises = true;
                for (int dy = -1; dy <= 1 && raises; ++dy) {
                    for (int dx = -1; dx <= 1 && raises; ++dx) {
                        const int nx = x + dx, ny = y + dy;
                        if ((dx == 0 && dy == 0) || nx < 0 || ny < 0 || nx >= width || ny >= height) continue;
                        const std::size_t j = static_cast<std::size_t>(ny) * width + nx;
                        if (!onSurface(classes[j])) continue;
                        for (std::size_t c = 0; c < channels; ++c) {
                            const double neighbour = planes.reference[c][j];
                            if (std::isfinite(neighbour)) step = std::max(step, std::fabs(neighbour - planes.reference[c][i]));
                        }
                        raises = error - fraction * step - ownHere > sofar;
                    }
                }
                if (raises) largest = std::max(sofar, std::max(0.0, error - fraction * step - ownHere));
            }
        }
    }
    return largest;
}

}  // namespace

std::optional<double> largestExcess(const ChannelPlanes& planes, std::span<const PixelClass> classes, PixelClass of,
                                    std::span<const std::uint8_t> judged, std::span<const float> allowance) {
    return largestExcessWith(planes, classes, of, judged, allowance);
}

std::optional<double> largestExcess(const ChannelPlanes& planes, std::span<const PixelClass> classes, PixelClass of,
                                    std::span<const std::uint8_t> judged, const SpecularAllowance& allowance) {
    return largestExcessWith(planes, classes, of, judged, allowance);
}

std::optional<double> largestExcessPlain(const ChannelPlanes& planes, std::span<const PixelClass> classes,
                                         PixelClass of, std::span<const std::uint8_t> judged,
                                         std::span<const float> allowance) {
    return largestExcessPlainWith(planes, classes, of, judged, allowance);
}

SpecularAllowance::SpecularAllowance(const image::Frame& reference, double relativeError)
    : relativeError(relativeError) {
    if (relativeError <= 0.0) return;
    for (std::string_view c : image::aov::specular) {
        if (!reference.hasChannel(c)) return;
    }
    r = reference.channel(image::aov::specular[0]);
    g = reference.channel(image::aov::specular[1]);
    b = reference.channel(image::aov::specular[2]);
}

std::vector<float> specularAllowance(const image::Frame& reference, double relativeError) {
    if (relativeError <= 0.0) return {};
    for (std::string_view c : image::aov::specular) {
        if (!reference.hasChannel(c)) return {};
    }
    const std::span<const float> r = reference.channel(image::aov::specular[0]);
    const std::span<const float> g = reference.channel(image::aov::specular[1]);
    const std::span<const float> b = reference.channel(image::aov::specular[2]);
    std::vector<float> allowance(r.size());
    for (std::size_t i = 0; i < r.size(); ++i) {
        const double term = std::max({r[i], g[i], b[i]});
        allowance[i] = std::isfinite(term) && term > 0.0 ? static_cast<float>(relativeError * term) : 0.0f;
    }
    return allowance;
}

PixelBuffer<std::uint8_t> continuousSeams(const image::Frame& reference, const image::Frame& test,
                                          std::span<const PixelClass> classes) {
    for (const image::Frame* frame : {&reference, &test}) {
        for (std::string_view n : image::aov::normal) {
            if (!frame->hasChannel(n)) return {};
        }
        // Flat shading takes one vertex's normal per triangle, whatever N interpolates:
        // discontinuous across every edge by definition.
        auto shading = frame->metadata().find(std::string(image::aov::shadingKey));
        if (shading != frame->metadata().end() && shading->second == "flat") return {};
    }
    std::array<std::span<const float>, 3> referenceNormal, testNormal;
    for (std::size_t c = 0; c < 3; ++c) {
        referenceNormal[c] = reference.channel(image::aov::normal[c]);
        testNormal[c] = test.channel(image::aov::normal[c]);
    }
    PixelBuffer<std::uint8_t> continuous(classes.size(), 0);
    for (std::size_t i = 0; i < classes.size(); ++i) {
        if (classes[i] != PixelClass::seam) continue;
        bool close = true;
        for (std::size_t c = 0; c < 3; ++c) {
            close &= std::fabs(testNormal[c][i] - referenceNormal[c][i]) <= continuousNormal;  // NaN: not close
        }
        continuous[i] = close;
    }
    return continuous;
}

}  // namespace shadecheck::compare
