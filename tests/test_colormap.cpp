// Tests of the error colormap: monotone lightness, its ends, clamping, the NaN color.
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <numbers>

#include <gtest/gtest.h>

#include "image/colormap.h"

namespace shadecheck::image {
namespace {

double hueDegrees(const OkLab& c) {
    double h = std::atan2(c.b, c.a) * 180.0 / std::numbers::pi;
    return h < 0.0 ? h + 360.0 : h;
}

TEST(Colormap, OkLabOfKnownColors) {
    // Ottosson's published value for sRGB red, and the neutral ends.
    OkLab red = okLabFromSrgb8({255, 0, 0});
    EXPECT_NEAR(red.L, 0.62796, 1e-4);
    EXPECT_NEAR(red.a, 0.22486, 1e-4);
    EXPECT_NEAR(red.b, 0.12585, 1e-4);
    OkLab white = okLabFromSrgb8({255, 255, 255});
    EXPECT_NEAR(white.L, 1.0, 1e-4);
    EXPECT_NEAR(white.a, 0.0, 1e-4);
    EXPECT_NEAR(white.b, 0.0, 1e-4);
    EXPECT_NEAR(okLabFromSrgb8({0, 0, 0}).L, 0.0, 1e-12);
}

TEST(Colormap, LightnessRisesStrictlyOver256Samples) {
    double previous = -1.0;
    for (int i = 0; i < 256; ++i) {
        const double L = okLabFromSrgb8(colormap(i / 255.0)).L;
        EXPECT_GT(L, previous) << "sample " << i;
        // ...and stays close to the linear design, 0.25 + 0.72 t.
        EXPECT_NEAR(L, colormapDarkest + (colormapLightest - colormapDarkest) * i / 255.0, 0.002)
            << "sample " << i;
        previous = L;
    }
}

TEST(Colormap, DarkBlueVioletToPaleYellow) {
    const OkLab dark = okLabFromSrgb8(colormap(0.0));
    EXPECT_NEAR(dark.L, 0.25, 0.002);
    EXPECT_NEAR(hueDegrees(dark), 285.0, 5.0);  // blue-violet
    const OkLab light = okLabFromSrgb8(colormap(1.0));
    EXPECT_NEAR(light.L, 0.97, 0.002);
    EXPECT_NEAR(hueDegrees(light), 100.0, 5.0);  // yellow
    EXPECT_LT(std::hypot(light.a, light.b), 0.1);  // pale
    // Through red: the hue turns 285 + 175 t degrees, 390 = 30 (red-orange) at t = 0.6.
    EXPECT_NEAR(hueDegrees(okLabFromSrgb8(colormap(0.6))), 30.0, 5.0);
}

TEST(Colormap, EveryColorIsChromatic) {
    // So the heat map's neutral grey background can never be read as a value.
    for (int i = 0; i <= 1024; ++i) {
        const OkLab c = okLabFromSrgb8(colormap(i / 1024.0));
        EXPECT_GT(std::hypot(c.a, c.b), 0.05) << "t = " << i / 1024.0;
    }
}

TEST(Colormap, ClampsOutsideZeroToOne) {
    const double inf = std::numeric_limits<double>::infinity();
    EXPECT_EQ(colormap(-0.5), colormap(0.0));
    EXPECT_EQ(colormap(-inf), colormap(0.0));
    EXPECT_EQ(colormap(1.5), colormap(1.0));
    EXPECT_EQ(colormap(inf), colormap(1.0));
}

TEST(Colormap, NanHasAColorNoValueHas) {
    const Rgb8 nan = colormap(std::numeric_limits<double>::quiet_NaN());
    EXPECT_EQ(nan, colormapNanColor);  // the color the legend's key shows for NaN
    for (int i = 0; i <= 4096; ++i) {
        const Rgb8 c = colormap(i / 4096.0);
        // Far from the NaN color: more than 100 levels away in some channel.
        int farthest = 0;
        for (int k = 0; k < 3; ++k) farthest = std::max(farthest, std::abs(int(c[k]) - int(nan[k])));
        EXPECT_GT(farthest, 100) << "t = " << i / 4096.0;
    }
}

}  // namespace
}  // namespace shadecheck::image
