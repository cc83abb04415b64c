// Every figure of two compare::ErrorStats, bit for bit: for the tests that hold a fast
// statistics path to its plain one.
#pragma once

#include <bit>
#include <cstdint>
#include <optional>
#include <string>

#include <gtest/gtest.h>

#include "compare/error_stats.h"

namespace shadecheck::test_support {

inline bool sameBits(const std::optional<double>& a, const std::optional<double>& b) {
    return a.has_value() == b.has_value() && (!a || std::bit_cast<std::uint64_t>(*a) == std::bit_cast<std::uint64_t>(*b));
}

inline void expectSameStats(const compare::ErrorStats& a, const compare::ErrorStats& b, const std::string& where) {
    EXPECT_EQ(a.pixels, b.pixels) << where;
    EXPECT_EQ(a.nonFinitePixels, b.nonFinitePixels) << where;
    EXPECT_TRUE(sameBits(a.mean, b.mean) && sameBits(a.rms, b.rms) && sameBits(a.psnr, b.psnr) &&
                sameBits(a.peak, b.peak) && sameBits(a.p99, b.p99) && sameBits(a.warnPercent, b.warnPercent) &&
                sameBits(a.failPercent, b.failPercent))
        << where << ": " << a << " against " << b;
    EXPECT_EQ(a.warnPixels, b.warnPixels) << where;
    EXPECT_EQ(a.failPixels, b.failPixels) << where;
    ASSERT_EQ(a.max.has_value(), b.max.has_value()) << where;
    if (a.max) {
        EXPECT_EQ(std::bit_cast<std::uint64_t>(a.max->error), std::bit_cast<std::uint64_t>(b.max->error)) << where;
        EXPECT_EQ(a.max->x, b.max->x) << where;
        EXPECT_EQ(a.max->y, b.max->y) << where;
        EXPECT_EQ(a.max->channel, b.max->channel) << where;
    }
    ASSERT_EQ(a.firstNonFinite.has_value(), b.firstNonFinite.has_value()) << where;
    if (a.firstNonFinite) {
        EXPECT_EQ(a.firstNonFinite->x, b.firstNonFinite->x) << where;
        EXPECT_EQ(a.firstNonFinite->y, b.firstNonFinite->y) << where;
        EXPECT_EQ(a.firstNonFinite->channel, b.firstNonFinite->channel) << where;
    }
}

}  // namespace shadecheck::test_support
