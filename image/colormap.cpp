// The error colormap, designed in OKLab and quantized to 8-bit sRGB.
#include "image/colormap.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace shadecheck::image {

namespace {

struct Linear {
    double r, g, b;
};

// OKLab <-> linear sRGB, with Ottosson's published matrices (M1, M2 and their inverses):
//   lms = M1 rgb,  (l', m', s') = cbrt(lms),  Lab = M2 (l', m', s').
Linear linearFromOkLab(const OkLab& c) {
    double l = c.L + 0.3963377774 * c.a + 0.2158037573 * c.b;
    double m = c.L - 0.1055613458 * c.a - 0.0638541728 * c.b;
    double s = c.L - 0.0894841775 * c.a - 1.2914855480 * c.b;
    l = l * l * l;
    m = m * m * m;
    s = s * s * s;
    return {4.0767416621 * l - 3.3077115913 * m + 0.2309699292 * s,
            -1.2684380046 * l + 2.6097574011 * m - 0.3413193965 * s,
            -0.0041960863 * l - 0.7034186147 * m + 1.7076147010 * s};
}

OkLab okLabFromLinear(const Linear& c) {
    double l = std::cbrt(0.4122214708 * c.r + 0.5363938370 * c.g + 0.0514459929 * c.b);
    double m = std::cbrt(0.2119034982 * c.r + 0.6806995451 * c.g + 0.1073969566 * c.b);
    double s = std::cbrt(0.0883024619 * c.r + 0.2817188376 * c.g + 0.6299787005 * c.b);
    return {0.2104542553 * l + 0.7936177850 * m - 0.0040720468 * s,
            1.9779984951 * l - 2.4285922050 * m + 0.4505937099 * s,
            0.0259040371 * l + 0.7827717662 * m - 0.8086757660 * s};
}

// The sRGB transfer function (IEC 61966-2-1) and its inverse, on [0, 1].
double encodeSrgb(double v) { return v <= 0.0031308 ? 12.92 * v : 1.055 * std::pow(v, 1.0 / 2.4) - 0.055; }
double decodeSrgb(double v) { return v <= 0.04045 ? v / 12.92 : std::pow((v + 0.055) / 1.055, 2.4); }

bool inGamut(const Linear& c) {
    // A hair of slack: the matrices are rounded to 10 digits, so white comes out 1 + 1e-10.
    constexpr double slack = 1e-9;
    return std::min({c.r, c.g, c.b}) >= -slack && std::max({c.r, c.g, c.b}) <= 1.0 + slack;
}

// The design, as lightness, hue and chroma along t:
//   L(t) = 0.25 + 0.72 t                 linear: equal steps of t look like equal steps
//   h(t) = 285 deg + 175 deg t           blue-violet (285) through magenta and red (390 =
//                                        30) and orange to yellow (460 = 100)
//   C(t) = 0.07 + 0.11 sin(pi t)         muted at the ends, where sRGB has little room for
//                                        chroma at such lightness, vivid in the middle
// Where C(t) leaves the sRGB gamut (the orange-yellow stretch), chroma is bisected down
// to the gamut's edge at the same L and h: only saturation gives way, never lightness.
OkLab design(double t) {
    const double L = colormapDarkest + (colormapLightest - colormapDarkest) * t;
    const double h = (285.0 + 175.0 * t) * std::numbers::pi / 180.0;
    auto at = [&](double chroma) { return OkLab{L, chroma * std::cos(h), chroma * std::sin(h)}; };
    double chroma = 0.07 + 0.11 * std::sin(std::numbers::pi * t);
    if (!inGamut(linearFromOkLab(at(chroma)))) {
        double inside = 0.0;
        double outside = chroma;
        for (int i = 0; i < 40; ++i) {  // 0.18 / 2^40: far below one 8-bit level
            const double mid = 0.5 * (inside + outside);
            (inGamut(linearFromOkLab(at(mid))) ? inside : outside) = mid;
        }
        chroma = inside;
    }
    return at(chroma);
}

double squaredDistance(const OkLab& x, const OkLab& y) {
    // Lightness weighted 4x (16x squared): the map's promise is about lightness, and
    // one 8-bit level can move L by about as much as the map's 0.0028 per 1/255 of t.
    const double dL = 4.0 * (x.L - y.L);
    return dL * dL + (x.a - y.a) * (x.a - y.a) + (x.b - y.b) * (x.b - y.b);
}

}  // namespace

OkLab okLabFromSrgb8(Rgb8 color) {
    return okLabFromLinear({decodeSrgb(color[0] / 255.0), decodeSrgb(color[1] / 255.0),
                            decodeSrgb(color[2] / 255.0)});
}

Rgb8 colormap(double t) {
    if (std::isnan(t)) return colormapNanColor;
    const OkLab target = design(std::clamp(t, 0.0, 1.0));
    const Linear linear = linearFromOkLab(target);
    // Rounding each channel on its own can move L by more than the map's step between
    // neighbouring samples; of the 8 colors one level below or above in each channel,
    // the nearest to the design keeps the lightness error well under that step.
    std::array<double, 3> level{};
    const std::array<double, 3> channels{linear.r, linear.g, linear.b};
    for (std::size_t k = 0; k < 3; ++k) {
        level[k] = std::floor(encodeSrgb(std::clamp(channels[k], 0.0, 1.0)) * 255.0);
    }
    Rgb8 best{};
    double bestDistance = std::numeric_limits<double>::infinity();
    for (int corner = 0; corner < 8; ++corner) {
        Rgb8 candidate{};
        for (std::size_t k = 0; k < 3; ++k) {
            const double up = (corner >> k) & 1;
            candidate[k] = static_cast<std::uint8_t>(std::min(255.0, level[k] + up));
        }
        const double distance = squaredDistance(okLabFromSrgb8(candidate), target);
        if (distance < bestDistance) {
            bestDistance = distance;
            best = candidate;
        }
    }
    return best;
}

}  // namespace shadecheck::image
