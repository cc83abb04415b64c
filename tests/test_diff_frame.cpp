// Tests of the difference frame (`compare --diff`): signed differences, error, class.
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
#include "report/diff_frame.h"

namespace shadecheck::report {
namespace {

using namespace shadecheck::compare;  // the comparisons these writers draw

using image::Frame;

Frame rgb(int width, int height, float value) {
    Frame f(width, height);
    for (const char* c : {"R", "G", "B"}) f.addChannel(c, value);
    return f;
}

void set(Frame& frame, std::string_view channel, int x, int y, float value) {
    frame.channel(channel)[static_cast<std::size_t>(y) * frame.width() + x] = value;
}

TEST(DiffFrame, SignedDifferencesAndTheirMagnitude) {
    Frame ref = rgb(4, 3, 0.5f);
    Frame test = rgb(4, 3, 0.5f);
    set(test, "R", 1, 2, 0.75f);   // +0.25
    set(test, "G", 1, 2, 0.375f);  // -0.125
    set(test, "B", 3, 0, 0.0f);    // -0.5
    Result r = compare::compare(ref, test);
    Frame diff = diffFrame(r, ref, test);

    EXPECT_EQ(diff.width(), 4);
    EXPECT_EQ(diff.height(), 3);
    EXPECT_EQ(diff.channelNames(), (std::vector<std::string>{"R", "G", "B", "error"}));
    EXPECT_EQ(diff.at("R", 1, 2), 0.25f);
    EXPECT_EQ(diff.at("G", 1, 2), -0.125f);
    EXPECT_EQ(diff.at("B", 1, 2), 0.0f);
    EXPECT_EQ(diff.at("error", 1, 2), 0.25f);  // max of |0.25|, |-0.125|, 0
    EXPECT_EQ(diff.at("B", 3, 0), -0.5f);
    EXPECT_EQ(diff.at("error", 3, 0), 0.5f);
    EXPECT_EQ(diff.at("R", 0, 0), 0.0f);
    EXPECT_EQ(diff.at("error", 0, 0), 0.0f);
    EXPECT_NE(diff.metadata().at(std::string(diffMetadataKey)).find("test - reference"), std::string::npos);
}

TEST(DiffFrame, ErrorsAreExactInDoubleAndRoundedOnceInTheFrame) {
    // 1 - 2^-30 is no float: a float subtraction gives 1, pixelErrors keeps it exactly.
    Frame ref = rgb(1, 1, 1.0f);
    Frame test = rgb(1, 1, 1.0f + std::ldexp(1.0f, -23));
    set(ref, "G", 0, 0, std::ldexp(1.0f, -30));
    set(test, "G", 0, 0, 1.0f);
    Result r = compare::compare(ref, test);
    std::vector<double> e = pixelErrors(r, ref, test);
    EXPECT_EQ(e[0], 1.0 - std::ldexp(1.0, -30));
    Frame diff = diffFrame(r, ref, test);
    EXPECT_EQ(diff.at("R", 0, 0), std::ldexp(1.0f, -23));
    EXPECT_EQ(diff.at("G", 0, 0), 1.0f);
    EXPECT_EQ(diff.at("error", 0, 0), 1.0f);
}

TEST(DiffFrame, NonFinitePixelsHaveNanError) {
    Frame ref = rgb(3, 1, 0.5f);
    Frame test = rgb(3, 1, 0.5f);
    set(test, "G", 0, 0, std::numeric_limits<float>::quiet_NaN());
    set(ref, "B", 1, 0, std::numeric_limits<float>::infinity());
    set(test, "R", 1, 0, 0.25f);
    Result r = compare::compare(ref, test);
    Frame diff = diffFrame(r, ref, test);
    EXPECT_TRUE(std::isnan(diff.at("error", 0, 0)));
    EXPECT_TRUE(std::isnan(diff.at("G", 0, 0)));
    EXPECT_EQ(diff.at("R", 0, 0), 0.0f);
    EXPECT_TRUE(std::isnan(diff.at("error", 1, 0)));  // not 0.25: the pixel is not measured
    EXPECT_EQ(diff.at("R", 1, 0), -0.25f);
    EXPECT_EQ(diff.at("B", 1, 0), -std::numeric_limits<float>::infinity());
    EXPECT_EQ(diff.at("error", 2, 0), 0.0f);
}

TEST(DiffFrame, OnlyTheComparedChannels) {
    Frame ref = rgb(2, 2, 0.5f);
    Frame test = rgb(2, 2, 0.5f);
    set(test, "R", 0, 0, 1.0f);  // not compared
    set(test, "G", 1, 1, 0.25f);
    CompareOptions options;
    options.channels = {"G"};
    Result r = compare::compare(ref, test, options);
    Frame diff = diffFrame(r, ref, test);
    EXPECT_EQ(diff.channelNames(), (std::vector<std::string>{"G", "error"}));
    EXPECT_EQ(diff.at("error", 0, 0), 0.0f);
    EXPECT_EQ(diff.at("error", 1, 1), 0.25f);
}

TEST(DiffFrame, ClassChannelHoldsThePixelClasses) {
    // Left half covered by one object (two triangles split at x = 4), right half background.
    auto frame = [] {
        Frame f = image::aov::makeRenderFrame(8, 4);
        for (int y = 0; y < 4; ++y) {
            for (int x = 0; x < 4; ++x) {
                set(f, "A", x, y, 1.0f);
                set(f, "objectID", x, y, 1.0f);
                set(f, "primID", x, y, x < 2 ? 0.0f : 1.0f);
            }
        }
        return f;
    };
    Frame ref = frame();
    Frame test = frame();
    for (int y = 0; y < 4; ++y) set(test, "primID", 2, y, 0.0f);  // the test gives column 2 to the left triangle
    Result r = compare::compare(ref, test);
    ASSERT_EQ(r.pixelClasses.size(), 32u);
    Frame diff = diffFrame(r, ref, test);
    ASSERT_TRUE(diff.hasChannel(diffClassChannel));
    for (int y = 0; y < 4; ++y) {
        for (int x = 0; x < 8; ++x) {
            EXPECT_EQ(diff.at(diffClassChannel, x, y),
                      static_cast<float>(r.pixelClasses[static_cast<std::size_t>(y) * 8 + x]));
        }
    }
    EXPECT_EQ(diff.at(diffClassChannel, 7, 0), 3.0f);  // background
    EXPECT_EQ(diff.at(diffClassChannel, 0, 0), 0.0f);  // interior
    EXPECT_EQ(diff.at(diffClassChannel, 2, 0), 4.0f);  // seam: another triangle in each frame
    EXPECT_FALSE(diffFrame(compare::compare(rgb(2, 2, 0), rgb(2, 2, 0)), rgb(2, 2, 0), rgb(2, 2, 0))
                     .hasChannel(diffClassChannel));
}

TEST(DiffFrame, FramesThatDoNotMatchTheResultAreRefused) {
    Frame ref = rgb(4, 4, 0.5f);
    Result r = compare::compare(ref, ref);
    EXPECT_THROW(diffFrame(r, rgb(4, 5, 0.5f), ref), std::invalid_argument);
    Frame noBlue(4, 4);
    noBlue.addChannel("R");
    noBlue.addChannel("G");
    EXPECT_THROW(diffFrame(r, ref, noBlue), std::invalid_argument);
}

TEST(DiffFrame, AComparedChannelNamedErrorIsRefused) {
    Frame ref(2, 2);
    ref.addChannel("error", 1.0f);
    Result r = compare::compare(ref, ref);
    EXPECT_THROW(diffFrame(r, ref, ref), std::invalid_argument);
}

TEST(DiffFrame, SurvivesAnExrRoundTripBitForBit) {
    Frame ref = rgb(5, 4, 0.5f);
    Frame test = rgb(5, 4, 0.5f);
    set(test, "B", 4, 3, 0.1f);
    set(test, "R", 2, 1, std::numeric_limits<float>::quiet_NaN());
    Result r = compare::compare(ref, test);
    Frame diff = diffFrame(r, ref, test);
    const auto path = std::filesystem::temp_directory_path() /
                      ("shadecheck-diff-" + std::to_string(::getpid()) + ".exr");
    image::writeExr(diff, path);
    Frame back = image::readExr(path);
    std::filesystem::remove(path);
    for (const std::string& name : diff.channelNames()) {
        for (int y = 0; y < 4; ++y) {
            for (int x = 0; x < 5; ++x) {
                const float a = diff.at(name, x, y);
                const float b = back.at(name, x, y);
                EXPECT_TRUE(a == b || (std::isnan(a) && std::isnan(b))) << name << " " << x << "," << y;
            }
        }
    }
    EXPECT_EQ(back.at("B", 4, 3), 0.1f - 0.5f);
}

}  // namespace
}  // namespace shadecheck::report
