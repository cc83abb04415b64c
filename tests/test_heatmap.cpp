// Tests of the heat map (`compare --heatmap`): colors of known errors, background, NaN,
// artifact outlines, legend, sizes from 1x1 to 4K, the PNG file and the command's options.
#include <cmath>
#include <filesystem>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <unistd.h>

#include "compare/compare.h"
#include "image/aov.h"
#include "image/exr_io.h"
#include "image/image_error.h"
#include "image/png_io.h"
#include "report/heatmap.h"
#include "report/heatmap_legend.h"
#include "report/pixel_font.h"
#include "support/run_command.h"
#include "support/temp_dir.h"

namespace shadecheck::report {
namespace {

using namespace shadecheck::compare;  // the comparisons these writers draw

using shadecheck::test_support::TempDir;

using image::Frame;
using image::Rgb8;

Frame rgb(int width, int height, float value) {
    Frame f(width, height);
    for (const char* c : {"R", "G", "B"}) f.addChannel(c, value);
    return f;
}

void set(Frame& frame, std::string_view channel, int x, int y, float value) {
    frame.channel(channel)[static_cast<std::size_t>(y) * frame.width() + x] = value;
}

// The canvas color at the centre of frame pixel (x, y).
Rgb8 heatAt(const Heatmap& h, int x, int y) {
    const int z = h.layout.zoom;
    return h.picture.at(x * z + z / 2, y * z + z / 2);
}

// What the documentation promises for error e.
Rgb8 expectedColor(double e, const HeatScale& scale) {
    const double t = heatPosition(e, scale);
    return image::colormap(std::round(t * heatmapColorSteps) / heatmapColorSteps);
}

const HeatmapOptions fourDecades{1e-4, 1.0};

TEST(HeatScale, PositionIsLogarithmic) {
    const HeatScale s{1e-4, 1.0};
    EXPECT_NEAR(heatPosition(1e-2, s), 0.5, 1e-12);
    EXPECT_NEAR(heatPosition(1e-3, s), 0.25, 1e-12);
    EXPECT_NEAR(heatPosition(std::sqrt(10.0) * 1e-1, s), 0.875, 1e-12);
    EXPECT_EQ(heatPosition(0.0, s), 0.0);
    EXPECT_EQ(heatPosition(1e-9, s), 0.0);
    EXPECT_EQ(heatPosition(7.0, s), 1.0);
}

TEST(HeatScale, AutomaticEndsAreDecadesFromTheLargestError) {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    const std::vector<double> errors{0.0, 0.003, 0.3, nan};
    HeatScale s = heatScale(errors);
    EXPECT_DOUBLE_EQ(s.maxError, 1.0);
    EXPECT_DOUBLE_EQ(s.minError, 1e-4);
    s = heatScale(std::vector<double>{0.01, 0.001});
    EXPECT_DOUBLE_EQ(s.maxError, 0.01);  // a power of ten stays itself
    EXPECT_DOUBLE_EQ(s.minError, 1e-6);
    s = heatScale(std::vector<double>{0.0, nan});
    EXPECT_DOUBLE_EQ(s.maxError, 1.0);
    s = heatScale(errors, {1e-6, std::nullopt});
    EXPECT_DOUBLE_EQ(s.minError, 1e-6);
    EXPECT_DOUBLE_EQ(s.maxError, 1.0);
    s = heatScale(errors, {0.5, std::nullopt});  // auto max raised to min * 10^4
    EXPECT_DOUBLE_EQ(s.maxError, 5000.0);
    s = heatScale(errors, {std::nullopt, 0.1});
    EXPECT_DOUBLE_EQ(s.minError, 1e-5);
}

TEST(HeatScale, BadOptionsAreRejected) {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    for (HeatmapOptions bad : {HeatmapOptions{0.0, 1.0}, HeatmapOptions{-1.0, std::nullopt},
                               HeatmapOptions{std::nullopt, nan}, HeatmapOptions{1.0, 1.0},
                               HeatmapOptions{2.0, 1.0},
                               HeatmapOptions{1e-3, std::numeric_limits<double>::infinity()}}) {
        EXPECT_THROW(validate(bad), std::invalid_argument);
    }
    EXPECT_NO_THROW(validate(HeatmapOptions{}));
    EXPECT_NO_THROW(validate(fourDecades));
}

TEST(HeatmapLegend, TicksAtDecadesOrAtTheEnds) {
    std::vector<LegendTick> ticks = legendTicks({1e-4, 1.0});
    ASSERT_EQ(ticks.size(), 5u);
    const char* labels[] = {"1e-4", "1e-3", "1e-2", "1e-1", "1e0"};
    for (std::size_t i = 0; i < 5; ++i) {
        EXPECT_EQ(ticks[i].label, labels[i]);
        EXPECT_NEAR(ticks[i].t, 0.25 * static_cast<double>(i), 1e-12);
    }
    ticks = legendTicks({3e-7, 20.0});  // decades inside only
    ASSERT_EQ(ticks.size(), 8u);
    EXPECT_EQ(ticks.front().label, "1e-6");
    EXPECT_EQ(ticks.back().label, "1e1");
    ticks = legendTicks({1e-3, 5e-3});  // one decade: the ends instead
    ASSERT_EQ(ticks.size(), 2u);
    EXPECT_EQ(ticks[0].label, "0.001");
    EXPECT_EQ(ticks[1].label, "0.005");
    EXPECT_EQ(ticks[0].t, 0.0);
    EXPECT_EQ(ticks[1].t, 1.0);
}

TEST(Heatmap, KnownErrorsGetTheColormapsColors) {
    Frame ref = rgb(16, 16, 0.5f);
    Frame test = rgb(16, 16, 0.5f);
    set(test, "G", 3, 4, 0.51f);    // ~1e-2: mid-scale
    set(test, "R", 3, 4, 0.5001f);  // smaller: the max over channels is G's
    set(test, "B", 10, 2, 0.499f);  // ~1e-3: a quarter
    set(test, "R", 12, 12, 1.5f);   // 1: the top
    Result r = compare::compare(ref, test);
    Heatmap h = renderHeatmap(r, ref, test, fourDecades);
    EXPECT_EQ(h.layout.zoom, 20);  // 16 pixels enlarged to 320
    EXPECT_EQ(heatAt(h, 3, 4), expectedColor(0.51f - 0.5, h.layout.scale));
    EXPECT_EQ(heatAt(h, 3, 4), image::colormap(0.5));  // 0.51f - 0.5 is within 1/2048 of t = 0.5
    EXPECT_EQ(heatAt(h, 10, 2), expectedColor(0.5 - 0.499f, h.layout.scale));
    EXPECT_EQ(heatAt(h, 12, 12), image::colormap(1.0));
    EXPECT_NE(heatAt(h, 3, 4), heatAt(h, 10, 2));
    // Every canvas pixel of a frame pixel's block has its color.
    const int z = h.layout.zoom;
    for (int dy = 0; dy < z; ++dy) {
        for (int dx = 0; dx < z; ++dx) EXPECT_EQ(h.picture.at(3 * z + dx, 4 * z + dy), heatAt(h, 3, 4));
    }
    // Without classes, zero error is background.
    EXPECT_EQ(heatAt(h, 0, 0), heatmapBackgroundColor);
}

TEST(Heatmap, NanAndInfinityAreFlagged) {
    Frame ref = rgb(16, 16, 0.5f);
    Frame test = rgb(16, 16, 0.5f);
    set(test, "B", 5, 5, std::numeric_limits<float>::quiet_NaN());
    set(ref, "R", 6, 5, std::numeric_limits<float>::infinity());
    Result r = compare::compare(ref, test);
    Heatmap h = renderHeatmap(r, ref, test);
    EXPECT_EQ(heatAt(h, 5, 5), image::colormapNanColor);
    EXPECT_EQ(heatAt(h, 6, 5), image::colormapNanColor);
    EXPECT_EQ(heatAt(h, 7, 5), heatmapBackgroundColor);
}

// 24x24, one object covering the left half (x < 12), two triangles split at y = 12.
Frame halfCovered() {
    Frame f = image::aov::makeRenderFrame(24, 24);
    for (int y = 0; y < 24; ++y) {
        for (int x = 0; x < 12; ++x) {
            set(f, "A", x, y, 1.0f);
            set(f, "objectID", x, y, 1.0f);
            set(f, "primID", x, y, y < 12 ? 0.0f : 1.0f);
            for (std::string_view c : image::aov::color) set(f, c, x, y, 0.25f);
        }
    }
    return f;
}

TEST(Heatmap, BackgroundIsGreyAndAPerfectSurfaceIsNot) {
    Frame ref = halfCovered();
    Frame test = halfCovered();
    set(test, "R", 4, 4, 0.35f);
    Result r = compare::compare(ref, test, {});
    ASSERT_FALSE(r.pixelClasses.empty());
    ASSERT_EQ(r.pixelClasses[20 * 24 + 20], PixelClass::background);
    Heatmap h = renderHeatmap(r, ref, test);
    EXPECT_EQ(heatAt(h, 20, 20), heatmapBackgroundColor);
    EXPECT_EQ(heatAt(h, 2, 20), image::colormap(0.0));  // interior, error 0: darkest, not grey
    // Either side of the silhouette: grey where there is no surface, the map's darkest
    // color on the surface's last column.
    ASSERT_EQ(r.pixelClasses[20 * 24 + 12], PixelClass::background);
    ASSERT_EQ(r.pixelClasses[20 * 24 + 11], PixelClass::interior);
    EXPECT_EQ(heatAt(h, 12, 20), heatmapBackgroundColor);
    EXPECT_EQ(heatAt(h, 11, 20), image::colormap(0.0));
    EXPECT_EQ(heatAt(h, 4, 4), expectedColor(0.35f - 0.25f, h.layout.scale));
}

// A result with one hand-made region per detector, at known boxes.
Result withRegions(const Frame& ref, const Frame& test) {
    Result r = compare::compare(ref, test);
    auto region = [](int minX, int minY, int maxX, int maxY) {
        Region g;
        g.minX = minX;
        g.minY = minY;
        g.maxX = maxX;
        g.maxY = maxY;
        return g;
    };
    Artifacts a;
    a.missedHighlight.regions = {region(5, 10, 8, 12)};
    a.smearedHighlight.regions = {region(20, 20, 22, 25)};
    a.faceting.regions = {region(30, 8, 33, 9), region(0, 30, 39, 39)};  // the second touches edges
    r.artifacts = a;
    return r;
}

TEST(Heatmap, RegionsAreOutlinedInTheirDetectorsColor) {
    Frame ref = rgb(40, 40, 0.5f);
    Frame test = rgb(40, 40, 0.5f);
    Heatmap h = renderHeatmap(withRegions(ref, test), ref, test);
    const int z = h.layout.zoom;
    ASSERT_EQ(z, 8);
    ASSERT_EQ(h.layout.line, 1);
    // The ring just outside the box: left, right, top and bottom edges, and not inside.
    EXPECT_EQ(h.picture.at(5 * z - 1, 11 * z), missedHighlightColor);
    EXPECT_EQ(h.picture.at(9 * z, 11 * z), missedHighlightColor);
    EXPECT_EQ(h.picture.at(6 * z, 10 * z - 1), missedHighlightColor);
    EXPECT_EQ(h.picture.at(6 * z, 13 * z), missedHighlightColor);
    EXPECT_EQ(h.picture.at(5 * z, 11 * z), heatmapBackgroundColor);
    EXPECT_EQ(h.picture.at(5 * z - 2, 11 * z), heatmapBackgroundColor);
    EXPECT_EQ(h.picture.at(20 * z - 1, 22 * z), smearedHighlightColor);
    EXPECT_EQ(h.picture.at(23 * z, 26 * z), smearedHighlightColor);  // bottom right corner
    EXPECT_EQ(h.picture.at(30 * z - 1, 9 * z), facetingColor);
    // A box on the image's edges is outlined on its own border pixels instead.
    EXPECT_EQ(h.picture.at(0, 35 * z), facetingColor);
    EXPECT_EQ(h.picture.at(40 * z - 1, 35 * z), facetingColor);
    EXPECT_EQ(h.picture.at(20 * z, 40 * z - 1), facetingColor);
    EXPECT_EQ(h.picture.at(20 * z, 30 * z - 1), facetingColor);
    // Labels "M1", "S1" on a black box just above each ring, in the detector's color.
    auto colorAbove = [&](int x0, int yRing, Rgb8 color) {
        int count = 0;
        for (int y = yRing - 9; y < yRing; ++y) {
            for (int x = x0; x < x0 + 13; ++x) count += h.picture.at(x, y) == color;
        }
        return count;
    };
    EXPECT_GT(colorAbove(5 * z - 1, 10 * z - 1, missedHighlightColor), 10);
    EXPECT_GT(colorAbove(20 * z - 1, 20 * z - 1, smearedHighlightColor), 10);
    EXPECT_EQ(h.picture.at(5 * z - 1, 10 * z - 2), (Rgb8{0, 0, 0}));  // label box corner
}

// The report's heat area: one pixel per frame pixel, the heat map's colors, no outline
// even where a region's ring would be.
TEST(Heatmap, HeatAreaAloneIsTheFramesSizeWithoutOutlines) {
    Frame ref = rgb(40, 40, 0.5f);
    Frame test = rgb(40, 40, 0.5f);
    set(test, "R", 7, 11, 0.6f);
    const Result result = withRegions(ref, test);
    Result plain = result;
    plain.artifacts.reset();
    const Heatmap whole = renderHeatmap(plain, ref, test);  // no outline, no label
    const Heatmap area = renderHeatArea(result, ref, test);
    ASSERT_EQ(40, area.picture.width());
    ASSERT_EQ(40, area.picture.height());
    EXPECT_EQ(1, area.layout.zoom);
    for (int y = 0; y < 40; ++y) {
        for (int x = 0; x < 40; ++x) {
            ASSERT_EQ(heatAt(whole, x, y), area.picture.at(x, y)) << x << ", " << y;
            ASSERT_NE(missedHighlightColor, area.picture.at(x, y)) << x << ", " << y;
            ASSERT_NE(facetingColor, area.picture.at(x, y)) << x << ", " << y;
        }
    }
    EXPECT_EQ(heatmapBackgroundColor, area.picture.at(4, 11)) << "where the ring is drawn on the heat map";
    EXPECT_NE(heatmapBackgroundColor, area.picture.at(7, 11));
}

TEST(Heatmap, SpecialColorsStandApartFromTheMap) {
    // At least 0.1 apart in OKLab from every color the map can give (0.1 is about the
    // distance from mid grey to a muted purple of the same lightness).
    for (Rgb8 special : {missedHighlightColor, smearedHighlightColor, facetingColor,
                         heatmapBackgroundColor, image::colormapNanColor}) {
        const image::OkLab s = image::okLabFromSrgb8(special);
        for (int i = 0; i <= heatmapColorSteps; ++i) {
            const image::OkLab c = image::okLabFromSrgb8(image::colormap(static_cast<double>(i) / heatmapColorSteps));
            EXPECT_GT(std::hypot(c.L - s.L, c.a - s.a, c.b - s.b), 0.1) << "step " << i;
        }
    }
}

TEST(Heatmap, LegendBelowTheImage) {
    Frame ref = rgb(40, 30, 0.5f);
    Frame test = rgb(40, 30, 0.5f);
    set(test, "G", 1, 1, 0.6f);
    Heatmap h = renderHeatmap(compare::compare(ref, test), ref, test);
    const HeatmapLayout& l = h.layout;
    EXPECT_EQ(l.image.width, 320);
    EXPECT_EQ(l.image.height, 240);
    EXPECT_EQ(h.picture.width(), 320);
    EXPECT_GT(h.picture.height(), 240 + 30);
    ASSERT_GE(l.colorBar.y, 240);
    ASSERT_LE(l.colorBar.y + l.colorBar.height, h.picture.height());
    EXPECT_EQ(h.picture.at(l.colorBar.x, l.colorBar.y), image::colormap(0.0));
    EXPECT_EQ(h.picture.at(l.colorBar.x + l.colorBar.width - 1, l.colorBar.y + l.colorBar.height - 1),
              image::colormap(1.0));
    // Text: bright pixels in the title rows (between the image and the bar) and in the
    // tick labels' rows (below the bar).
    auto brightIn = [&](int y0, int y1) {
        int count = 0;
        for (int y = y0; y < y1; ++y) {
            for (int x = 0; x < h.picture.width(); ++x) count += h.picture.at(x, y)[0] > 200;
        }
        return count;
    };
    EXPECT_GT(brightIn(240, l.colorBar.y), 100);
    EXPECT_GT(brightIn(l.colorBar.y + l.colorBar.height, h.picture.height()), 100);
    // Every character the legend writes has a glyph.
    for (char c : std::string("max |test-ref| (linear), log scale background NaN/inf "
                              "M missed highlight S smeared highlight F faceting 0123456789e-+.")) {
        EXPECT_TRUE(hasGlyph(c)) << "'" << c << "'";
    }
}

TEST(Heatmap, SizesFromOnePixelTo4K) {
    struct Case {
        int width, height, zoom, textScale, canvasWidth;
    };
    for (Case c : {Case{1, 1, 320, 1, 320}, Case{16, 16, 20, 1, 320}, Case{640, 480, 1, 2, 640},
                   Case{2, 5000, 1, 1, 320}, Case{3840, 2160, 1, 5, 3840}}) {
        Frame ref = rgb(c.width, c.height, 0.5f);
        Frame test = rgb(c.width, c.height, 0.5f);
        set(test, "R", c.width - 1, c.height - 1, 1.5f);  // error 1: the auto scale's top
        Heatmap h = renderHeatmap(compare::compare(ref, test), ref, test);
        EXPECT_EQ(h.layout.zoom, c.zoom) << c.width << "x" << c.height;
        EXPECT_EQ(h.layout.textScale, c.textScale) << c.width << "x" << c.height;
        EXPECT_EQ(h.picture.width(), c.canvasWidth) << c.width << "x" << c.height;
        EXPECT_GT(h.picture.height(), c.height * c.zoom) << c.width << "x" << c.height;
        EXPECT_EQ(heatAt(h, c.width - 1, c.height - 1), image::colormap(1.0));
    }
}

TEST(Heatmap, FramesThatDoNotMatchTheResultAreRefused) {
    Frame ref = rgb(8, 8, 0.5f);
    Result r = compare::compare(ref, ref);
    EXPECT_THROW(renderHeatmap(r, rgb(8, 9, 0.5f), ref), std::invalid_argument);
    EXPECT_THROW(renderHeatmap(r, ref, ref, HeatmapOptions{1.0, 0.5}), std::invalid_argument);
}

TEST(Heatmap, WrittenAsThePngOfItsPixels) {
    TempDir dir("heatmap");
    Frame ref = rgb(20, 10, 0.5f);
    Frame test = rgb(20, 10, 0.5f);
    set(test, "G", 3, 3, 0.25f);
    Result r = compare::compare(ref, test);
    const auto png = dir.path / "h.png";
    writeHeatmap(r, ref, test, png);
    const Heatmap h = renderHeatmap(r, ref, test);
    Frame back = image::readImage(png);
    ASSERT_EQ(back.width(), h.picture.width());
    ASSERT_EQ(back.height(), h.picture.height());
    for (int y = 0; y < back.height(); y += 7) {
        for (int x = 0; x < back.width(); x += 5) {
            const Rgb8 c = h.picture.at(x, y);
            ASSERT_EQ(back.at("R", x, y), c[0] / 255.0f) << x << "," << y;
            ASSERT_EQ(back.at("G", x, y), c[1] / 255.0f) << x << "," << y;
            ASSERT_EQ(back.at("B", x, y), c[2] / 255.0f) << x << "," << y;
        }
    }
    // A directory that does not exist: ImageError naming the path, and no file.
    const auto bad = dir.path / "missing" / "h.png";
    try {
        writeHeatmap(r, ref, test, bad);
        ADD_FAILURE() << "no ImageError";
    } catch (const image::ImageError& error) {
        EXPECT_EQ(std::string(error.what()).rfind(bad.string() + ": ", 0), 0u) << error.what();
    }
    EXPECT_FALSE(std::filesystem::exists(bad));
    EXPECT_THROW(image::writePngRgb8(2, 2, std::vector<std::uint8_t>(11), dir.path / "x.png"),
                 std::invalid_argument);
}

// End to end: `shadecheck compare --heatmap --diff` on two render EXRs.
TEST(Heatmap, CompareCommandWritesHeatmapAndDiff) {
    TempDir dir("heatmap");
    Frame ref = halfCovered();
    Frame test = halfCovered();
    set(test, "R", 4, 4, 0.35f);
    const std::string a = (dir.path / "ref.exr").string();
    const std::string b = (dir.path / "test.exr").string();
    image::writeExr(ref, a);
    image::writeExr(test, b);
    const std::string command = std::string(SHADECHECK_BINARY) + " compare " + a + " " + b;
    const auto png = dir.path / "h.png";
    const auto exr = dir.path / "d.exr";
    test_support::CommandResult run =
        test_support::runCommand(command + " --heatmap " + png.string() + " --diff " + exr.string());
    EXPECT_EQ(run.exitCode, 2) << run.err;  // one pixel off by 0.1 fails the default thresholds
    Frame heat = image::readImage(png);
    EXPECT_EQ(heat.width(), 24 * 14);  // zoom ceil(320 / 24)
    EXPECT_GT(heat.height(), 24 * 14);
    Frame diff = image::readExr(exr);
    EXPECT_EQ(diff.at("R", 4, 4), 0.35f - 0.25f);
    EXPECT_EQ(diff.at("error", 4, 4), 0.35f - 0.25f);
    EXPECT_EQ(diff.at("class", 20, 20), 3.0f);

    // Bad output paths: exit 4, a line naming the path, and no file.
    for (const char* option : {" --heatmap ", " --diff "}) {
        const auto bad = dir.path / "missing" / "out";
        run = test_support::runCommand(command + option + bad.string());
        EXPECT_EQ(run.exitCode, 4) << option << run.err;
        EXPECT_NE(run.err.find(bad.string()), std::string::npos) << run.err;
        EXPECT_FALSE(std::filesystem::exists(bad));
    }
    const auto unused = dir.path / "unused.png";
    run = test_support::runCommand(command + " --heatmap " + unused.string() + " --heatmap-min 0");
    EXPECT_EQ(run.exitCode, 4) << run.err;
    EXPECT_FALSE(std::filesystem::exists(unused));
    run = test_support::runCommand(command + " --heatmap " + unused.string() +
                                   " --heatmap-min 1e-6 --heatmap-max 1e-2");
    EXPECT_EQ(run.exitCode, 2) << run.err;
    // The error 0.1 at (4, 4) is above the given top, 1e-2, so it has the map's top color
    // (with the automatic scale, 1e-4 to 1, it would be at t = 0.75).
    Frame explicitScale = image::readImage(unused);
    const Rgb8 top = image::colormap(1.0);
    const int centre = 4 * 14 + 7;
    EXPECT_EQ(explicitScale.at("R", centre, centre), top[0] / 255.0f);
    EXPECT_EQ(explicitScale.at("G", centre, centre), top[1] / 255.0f);
    EXPECT_EQ(explicitScale.at("B", centre, centre), top[2] / 255.0f);
}

}  // namespace
}  // namespace shadecheck::report
