// The error beyond what the picture explains (compare/gradient_excess.h): the slope of the
// reference and, with CompareOptions::specularRelativeError, a share of each pixel's own
// specular term.
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "compare/compare.h"
#include "compare/gradient_excess.h"
#include "compare/metrics.h"
#include "image/aov.h"

namespace shadecheck::compare {
namespace {

using image::Frame;

// 8x8, one triangle of one object everywhere, flat colour 0.5 and specular term `lobe`.
Frame flatSurface(float lobe) {
    Frame f = image::aov::makeRenderFrame(8, 8);
    for (std::size_t i = 0; i < f.channel("A").size(); ++i) {
        f.channel("A")[i] = 1.0f;
        f.channel("objectID")[i] = 0.0f;
        f.channel("primID")[i] = 0.0f;
        for (std::string_view c : image::aov::color) f.channel(c)[i] = 0.5f;
        for (std::string_view c : image::aov::specular) f.channel(c)[i] = lobe;
    }
    return f;
}

void addToColor(Frame& f, int x, int y, float delta) {
    for (std::string_view c : image::aov::color) f.channel(c)[static_cast<std::size_t>(y) * f.width() + x] += delta;
}

double interiorExcess(const Frame& reference, const Frame& test, double specularRelativeError) {
    CompareOptions options;
    options.specularRelativeError = specularRelativeError;
    return *metricValue(compare(reference, test, options), "interior.excess");
}

TEST(SpecularAllowance, IsTheRelativeErrorTimesTheLargestSpecularChannel) {
    Frame reference = flatSurface(0.25f);
    reference.channel("specular.G")[3] = 0.5f;
    const std::vector<float> allowance = specularAllowance(reference, 1e-3);
    ASSERT_EQ(allowance.size(), 64u);
    EXPECT_FLOAT_EQ(allowance[0], 2.5e-4f);
    EXPECT_FLOAT_EQ(allowance[3], 5e-4f);
    EXPECT_TRUE(specularAllowance(reference, 0.0).empty());
}

TEST(SpecularAllowance, NothingWhereTheTermIsNotAFiniteRadiance) {
    Frame reference = flatSurface(0.25f);
    for (std::string_view c : image::aov::specular) {
        reference.channel(c)[1] = std::numeric_limits<float>::quiet_NaN();
        reference.channel(c)[2] = -1.0f;
    }
    const std::vector<float> allowance = specularAllowance(reference, 1e-3);
    EXPECT_EQ(allowance[1], 0.0f);
    EXPECT_EQ(allowance[2], 0.0f);
    Frame plain(8, 8);  // no specular layer: nothing to be relative to
    EXPECT_TRUE(specularAllowance(plain, 1e-3).empty());
}

// An error of 2e-4 on one pixel whose specular term is 0.4: allowed once the relative
// error reaches 2e-4 / 0.4 = 5e-4, and only what is beyond the allowance remains.
TEST(SpecularAllowance, TheExcessIsWhatTheSpecularShareDoesNotExplain) {
    const Frame reference = flatSurface(0.4f);
    Frame test = reference;
    addToColor(test, 4, 4, 2e-4f);
    const double error = std::fabs((0.5f + 2e-4f) - 0.5f);
    EXPECT_DOUBLE_EQ(interiorExcess(reference, test, 0.0), error);
    EXPECT_NEAR(interiorExcess(reference, test, 2.5e-4), error - 1e-4, 1e-9);
    EXPECT_EQ(interiorExcess(reference, test, 1e-3), 0.0);
    CompareOptions options;
    options.specularRelativeError = 1e-3;
    EXPECT_EQ(compare(reference, test, options).classes->specularRelativeError, 1e-3) << "kept for the reports";
}

// The allowance is the reference's term: a test frame whose own lobe is large earns
// nothing (the rasterizer's specular layer is what is under scrutiny).
TEST(SpecularAllowance, ComesFromTheReferenceNotTheTest) {
    const Frame reference = flatSurface(0.0f);
    Frame test = flatSurface(0.9f);
    addToColor(test, 4, 4, 2e-4f);
    EXPECT_GT(interiorExcess(reference, test, 1e-2), 1.9e-4);
}

// The allowance computed in place gives the floats of the plain plane, and so the same
// excess, for terms that are zero, negative, tiny, huge, NaN or infinite.
TEST(SpecularAllowance, InPlaceIsThePlanesFloatsBitForBit) {
    Frame reference = flatSurface(0.0f);
    Frame test = flatSurface(0.0f);
    const float values[] = {0.0f, -0.5f, 0.25f, 3e38f, std::numeric_limits<float>::denorm_min(),
                            std::numeric_limits<float>::quiet_NaN(), std::numeric_limits<float>::infinity(), 1.0f};
    for (std::size_t i = 0; i < reference.pixelCount(); ++i) {
        reference.channel("specular.R")[i] = values[i % 8];
        reference.channel("specular.G")[i] = values[(i / 8) % 8];
        reference.channel("specular.B")[i] = values[(i + 3) % 8];
        for (std::string_view c : image::aov::color) test.channel(c)[i] = 0.5f + 1e-3f * static_cast<float>(i % 5);
    }
    for (double relativeError : {0.0, 1e-7, 0.5}) {
        const std::vector<float> plane = specularAllowance(reference, relativeError);
        const SpecularAllowance inPlace(reference, relativeError);
        ASSERT_EQ(inPlace.empty(), plane.empty()) << relativeError;
        for (std::size_t i = 0; i < plane.size(); ++i) {
            EXPECT_EQ(std::bit_cast<std::uint32_t>(inPlace[i]), std::bit_cast<std::uint32_t>(plane[i])) << i;
        }
        const PixelClasses classes = classifyPixels(reference, test, SurfaceMatch::sameMesh);
        const ChannelPlanes planes = planesOf(reference, test, {"R", "G", "B"});
        EXPECT_EQ(largestExcess(planes, classes, PixelClass::interior, {}, inPlace),
                  largestExcess(planes, classes, PixelClass::interior, {}, plane));
    }
}

TEST(SpecularAllowance, ANegativeOrNonFiniteShareIsRejected) {
    const Frame f = flatSurface(0.1f);
    for (double bad : {-1e-6, std::numeric_limits<double>::infinity(), std::numeric_limits<double>::quiet_NaN()}) {
        CompareOptions options;
        options.specularRelativeError = bad;
        EXPECT_THROW(compare(f, f, options), std::invalid_argument) << bad;
    }
}

}  // namespace
}  // namespace shadecheck::compare
