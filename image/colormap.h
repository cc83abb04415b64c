// shadecheck's error colormap: dark blue-violet through red and orange to pale yellow,
// with perceived lightness rising linearly, so brighter always means larger.
#pragma once

#include <array>
#include <cstdint>

namespace shadecheck::image {

// An 8-bit sRGB color: red, green, blue levels 0..255 (gamma-encoded, as PNG stores them).
using Rgb8 = std::array<std::uint8_t, 3>;

// A color in OKLab (Björn Ottosson, 2020): L is perceived lightness (0 black, 1 white),
// a and b the green-red and blue-yellow axes; chroma = hypot(a, b), hue = atan2(b, a).
struct OkLab {
    double L = 0.0;
    double a = 0.0;
    double b = 0.0;
};

// The color colormap gives NaN: pure magenta, far brighter and more saturated than the
// map's own purples (L 0.70, chroma 0.32 against L <= 0.45, chroma <= 0.15), so it can
// never be read as a value.
inline constexpr Rgb8 colormapNanColor{255, 0, 255};

// The lightness range of the map (OKLab L at t = 0 and t = 1).
inline constexpr double colormapDarkest = 0.25;
inline constexpr double colormapLightest = 0.97;

// The map at t in [0, 1]; t outside is clamped, NaN gives colormapNanColor. Designed in
// OKLab (see colormap.cpp): L = 0.25 + 0.72 t exactly before quantization, and the 8-bit
// color is the one nearest to that design, so L still rises strictly over 256 samples.
Rgb8 colormap(double t);

// The OKLab coordinates of an 8-bit sRGB color (sRGB transfer function undone first).
OkLab okLabFromSrgb8(Rgb8 color);

}  // namespace shadecheck::image
