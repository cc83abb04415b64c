// Tests of compare/'s statistics, channel selection, thresholds, verdicts, exit codes,
// gate metrics and reports, on small synthetic frames whose figures are known exactly.
#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <limits>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#if defined(__SSE__)
#include <xmmintrin.h>
#endif
#include <unistd.h>

#include "compare/compare.h"
#include "compare/metrics.h"
#include "compare/not_comparable.h"
#include "compare/rank_histogram.h"
#include "compare/read_pair.h"
#include "image/aov.h"
#include "image/exr_io.h"
#include "image/image_error.h"
#include "report/json_report.h"
#include "report/text_report.h"
#include "support/same_stats.h"

namespace shadecheck::compare {
namespace {

using namespace shadecheck::report;  // the writers of the results under test

using image::Frame;
using test_support::expectSameStats;
using Names = std::vector<std::string>;
constexpr double inf = std::numeric_limits<double>::infinity();
constexpr float nan = std::numeric_limits<float>::quiet_NaN();

// A frame with the given channels, every value `fill`.
Frame flat(int width, int height, float fill, const Names& channels = {"R", "G", "B"}) {
    Frame frame(width, height);
    for (const std::string& c : channels) frame.addChannel(c, fill);
    return frame;
}

void set(Frame& frame, std::string_view channel, int x, int y, float value) {
    frame.channel(channel)[static_cast<std::size_t>(y) * frame.width() + x] = value;
}

// Options with both thresholds at `t` (and everything else idiff's defaults).
CompareOptions at(double warn, double fail) {
    CompareOptions o;
    o.thresholds.warn = warn;
    o.thresholds.fail = fail;
    return o;
}

// 4x4 RGB at 0.5 with differences 0.25 at (1, 1) R, 0.5 at (2, 2) B (exact in binary):
// sum d = 0.75, sum d^2 = 0.3125 over 48 values.
struct KnownPair {
    Frame reference = flat(4, 4, 0.5f);
    Frame test = flat(4, 4, 0.5f);
    KnownPair() {
        set(test, "R", 1, 1, 0.75f);
        set(test, "B", 2, 2, 0.0f);
    }
};

TEST(CompareStats, MeanRmsPsnrMaxAreIdiffsFormulas) {
    KnownPair pair;
    Result r = compare(pair.reference, pair.test);
    const ErrorStats& s = r.overall;
    EXPECT_EQ(r.channels, (Names{"R", "G", "B"}));
    EXPECT_EQ(s.pixels, 16u);
    ASSERT_TRUE(s.mean && s.rms && s.psnr && s.max && s.p99) << s;
    EXPECT_DOUBLE_EQ(*s.mean, 0.75 / 48);
    EXPECT_DOUBLE_EQ(*s.rms, std::sqrt(0.3125 / 48));
    EXPECT_DOUBLE_EQ(*s.psnr, 20 * std::log10(1 / std::sqrt(0.3125 / 48)));  // peak 1
    EXPECT_EQ(s.peak, 1.0);
    EXPECT_EQ(s.max->error, 0.5);
    EXPECT_EQ(s.max->x, 2);
    EXPECT_EQ(s.max->y, 2);
    EXPECT_EQ(s.max->channel, "B");
    EXPECT_EQ(s.max->reference, (std::vector<float>{0.5f, 0.5f, 0.5f}));
    EXPECT_EQ(s.max->test, (std::vector<float>{0.5f, 0.5f, 0.0f}));
    EXPECT_EQ(s.warnPixels, 2u);
    EXPECT_EQ(s.failPixels, 2u);
    EXPECT_DOUBLE_EQ(*s.failPercent, 12.5);
    EXPECT_EQ(r.verdict, Verdict::fail);
}

TEST(CompareStats, PsnrPeakIsTheLargestMagnitudeAboveOne) {
    // idiff 2.4.7 prints 32.3754 for this pair: peak 3 (|-3|), not 1.
    Frame ref = flat(4, 4, -3.0f);
    Frame test = flat(4, 4, -3.0f);
    set(test, "R", 0, 0, -2.5f);
    Result r = compare(ref, test);
    EXPECT_EQ(r.overall.peak, 3.0);
    EXPECT_NEAR(*r.overall.psnr, 32.3754, 5e-5);
    EXPECT_DOUBLE_EQ(*r.overall.psnr, 20 * std::log10(3.0 / std::sqrt(0.25 / 48)));
    // A larger value in the test raises the peak too.
    set(test, "B", 3, 3, 5.0f);
    EXPECT_EQ(compare(ref, test).overall.peak, 5.0);
}

TEST(CompareStats, MaxErrorTiesGoToTheFirstPixelInScanOrder) {
    // Equal errors at (1, 1) G, (2, 1) R and (1, 0) B: (1, 0) comes first, row by row.
    Frame ref = flat(3, 3, 0.5f);
    Frame test = flat(3, 3, 0.5f);
    set(test, "G", 1, 1, 0.75f);
    set(test, "R", 2, 1, 0.75f);
    set(test, "B", 1, 0, 0.25f);
    Result r = compare(ref, test);
    ASSERT_TRUE(r.overall.max);
    EXPECT_EQ(r.overall.max->x, 1);
    EXPECT_EQ(r.overall.max->y, 0);
    EXPECT_EQ(r.overall.max->channel, "B");
}

TEST(CompareStats, P99IsTheNearestRankPercentileOfPerPixelMaxError) {
    // 200 pixels, pixel i has error (i + 1) / 256 in R and half of it in G: the per-pixel
    // error is the R one; rank ceil(0.99 * 200) = 198 holds 198 / 256.
    Frame ref = flat(200, 1, 0.0f);
    Frame test = flat(200, 1, 0.0f);
    for (int i = 0; i < 200; ++i) {
        set(test, "R", i, 0, (i + 1) / 256.0f);
        set(test, "G", i, 0, (i + 1) / 512.0f);
    }
    // Shuffle deterministically so that the order of pixels does not matter.
    std::span<float> r = test.channel("R");
    std::span<float> g = test.channel("G");
    for (int i = 0; i < 200; ++i) {
        std::swap(r[i], r[(i * 37) % 200]);
        std::swap(g[i], g[(i * 37) % 200]);
    }
    Result result = compare(ref, test);
    ASSERT_TRUE(result.overall.p99);
    EXPECT_EQ(*result.overall.p99, 198 / 256.0);

    // Under 100 pixels the nearest rank is the last one: p99 = max.
    Result small = compare(flat(5, 5, 0.0f), [] {
        Frame t = flat(5, 5, 0.0f);
        set(t, "G", 3, 4, 0.125f);
        return t;
    }());
    EXPECT_EQ(*small.overall.p99, 0.125);
    EXPECT_EQ(*small.overall.p99, small.overall.max->error);
}

TEST(CompareStats, RankHistogramSelectsExactlyWhatASortGives) {
    // Values over 12 orders of magnitude, many ties, zeros: every rank equals the sort's.
    std::vector<double> values;
    unsigned state = 7;
    for (int i = 0; i < 5000; ++i) {
        state = state * 1664525u + 1013904223u;
        double v = (state % 5 == 0) ? 0.0 : std::ldexp(1.0 + (state % 1000) / 1000.0, -int(state % 40));
        values.push_back(state % 7 == 0 ? 0.25 : v);
    }
    RankHistogram histogram;
    for (double v : values) histogram.add(v);
    std::vector<double> sorted = values;
    std::sort(sorted.begin(), sorted.end());
    for (std::size_t k : {std::size_t{1}, std::size_t{2}, std::size_t{999}, std::size_t{2500},
                          std::size_t{4950}, std::size_t{5000}}) {
        RankHistogram::Position where = histogram.locate(k);
        std::vector<double> bucket;
        for (double v : values) {
            if (RankHistogram::bucketOf(v) == where.bucket) bucket.push_back(v);
        }
        EXPECT_EQ(selectRank(bucket, where.rankInBucket), sorted[k - 1]) << k;
    }
    EXPECT_THROW(histogram.locate(0), std::out_of_range);
    EXPECT_THROW(histogram.locate(5001), std::out_of_range);
}

// A frame large enough to be measured in many blocks on every core: the figures must be
// those of one walk in scan order, bit for bit, whatever thread computed which block.
TEST(CompareStats, LargeFramesGiveTheFiguresOfOneWalkInScanOrder) {
    const int width = 1024, height = 640;  // 655360 pixels: 10 blocks of 2^16
    Frame ref(width, height);
    Frame test(width, height);
    std::uint32_t state = 4242;
    for (const char* c : {"R", "G", "B"}) {
        std::span<float> a = ref.addChannel(c);
        std::span<float> b = test.addChannel(c);
        for (std::size_t i = 0; i < a.size(); ++i) {
            state = state * 1664525u + 1013904223u;
            a[i] = static_cast<float>(state >> 8) / 16777216.0f * 3.0f - 1.0f;
            state = state * 1664525u + 1013904223u;
            b[i] = a[i] + (static_cast<float>(state >> 8) / 16777216.0f - 0.5f) * 1e-3f;
        }
    }
    // The largest error twice, in two blocks: the first in scan order is the maximum.
    // Non-finite values in later blocks only: the first of them is reported.
    const std::size_t first = 3 * 65536 + 17, second = 7 * 65536 + 5;
    ref.channel("G")[first] = 0.25f;
    test.channel("G")[first] = 0.75f;
    ref.channel("R")[second] = 0.5f;
    test.channel("R")[second] = 1.0f;
    test.channel("B")[5 * 65536 + 3] = nan;
    ref.channel("R")[9 * 65536 + 1] = std::numeric_limits<float>::infinity();

    // The reference figures, computed the plain way: one pass, sums in scan order.
    std::vector<double> sum(3, 0.0), sumSquares(3, 0.0);
    std::vector<double> errors;
    std::size_t pixels = 0;
    for (std::size_t i = 0; i < ref.pixelCount(); ++i) {
        bool finite = true;
        for (const char* c : {"R", "G", "B"}) {
            finite = finite && std::isfinite(ref.channel(c)[i]) &&
                     std::isfinite(test.channel(c)[i]);
        }
        if (!finite) continue;
        ++pixels;
        double e = 0.0;
        for (int c = 0; c < 3; ++c) {
            const char* name = std::array{"R", "G", "B"}[c];
            double d = std::fabs(double{test.channel(name)[i]} - ref.channel(name)[i]);
            sum[c] += d;
            sumSquares[c] += d * d;
            e = std::max(e, d);
        }
        errors.push_back(e);
    }
    std::sort(errors.begin(), errors.end());
    const double values = static_cast<double>(pixels) * 3.0;

    const ErrorStats s = compare(ref, test).overall;
    ASSERT_TRUE(s.mean && s.rms && s.p99 && s.max && s.firstNonFinite) << s;
    EXPECT_EQ(s.pixels, pixels);
    EXPECT_EQ(s.nonFinitePixels, 2u);
    EXPECT_EQ(*s.mean, (sum[0] + sum[1] + sum[2]) / values);
    EXPECT_EQ(*s.rms, std::sqrt((sumSquares[0] + sumSquares[1] + sumSquares[2]) / values));
    EXPECT_EQ(*s.p99, errors[(99 * pixels + 99) / 100 - 1]);
    EXPECT_EQ(s.max->x, static_cast<int>(first % width));
    EXPECT_EQ(s.max->y, static_cast<int>(first / width));
    EXPECT_EQ(s.max->channel, "G");
    EXPECT_EQ(s.firstNonFinite->x, 3);
    EXPECT_EQ(s.firstNonFinite->y, static_cast<int>(5 * 65536 / width));
    EXPECT_EQ(s.firstNonFinite->channel, "B");
    EXPECT_FALSE(s.firstNonFinite->inReference);
    // Run to run, the same bits.
    EXPECT_EQ(toJson(compare(ref, test)).dump(), toJson(compare(ref, test)).dump());
}

#if defined(__SSE__)
// With flush-to-zero on, as Embree's threads run, a float difference below the smallest
// normal float comes out 0; the statistics are in double and must not change.
TEST(CompareStats, FlushToZeroDoesNotChangeTheFigures) {
    Frame ref = flat(200, 1, 1.5e-38f, {"R"});
    Frame test = flat(200, 1, 1.5e-38f, {"R"});
    std::span<float> t = test.channel("R");
    for (int i = 0; i < 200; ++i) {
        for (int step = 0; step <= i; ++step) t[i] = std::nextafter(t[i], 1.0f);  // i + 1 ulp
    }
    const Result plain = compare(ref, test);
    ASSERT_TRUE(plain.overall.p99);
    EXPECT_EQ(*plain.overall.p99, std::ldexp(198.0, -149));  // rank 198 of 200: 198 ulp
    const unsigned int saved = _mm_getcsr();
    for (unsigned int mode : {0x8000u, 0x8040u}) {  // FTZ; FTZ and DAZ, as Embree sets
        _mm_setcsr(saved | mode);
        const Result flushed = compare(ref, test);
        _mm_setcsr(saved);
        EXPECT_EQ(toJson(flushed).dump(), toJson(plain).dump()) << "MXCSR bits " << mode;
    }
}
#endif

TEST(CompareStats, MostlyIdenticalFramesHaveP99Zero) {
    // Over 99% of the pixels without error: the percentile is exactly 0.
    Frame ref = flat(1000, 600, 0.5f);
    Frame test = flat(1000, 600, 0.5f);
    for (int x = 0; x < 1000; x += 2) set(test, "G", x, 7, 0.75f);
    const ErrorStats s = compare(ref, test).overall;
    ASSERT_TRUE(s.p99 && s.max) << s;
    EXPECT_EQ(*s.p99, 0.0);
    EXPECT_EQ(s.max->error, 0.25);
    EXPECT_EQ(s.failPixels, 500u);
}

TEST(CompareStats, IdenticalFramesHaveInfinitePsnrAndPass) {
    Frame a = flat(4, 4, 0.25f);
    Result r = compare(a, a);
    ASSERT_TRUE(r.overall.psnr);
    EXPECT_EQ(*r.overall.psnr, inf);
    EXPECT_EQ(*r.overall.mean, 0.0);
    EXPECT_EQ(*r.overall.rms, 0.0);
    EXPECT_EQ(r.overall.max->error, 0.0);
    EXPECT_EQ(r.verdict, Verdict::pass);
    EXPECT_TRUE(r.reasons.empty());
    EXPECT_EQ(metricValue(r, "overall.psnr"), inf);
}

TEST(CompareStats, ThresholdsAreStrict) {
    // One difference of exactly 0.25: not over 0.25, over 0.2499.
    Frame ref = flat(2, 2, 0.5f);
    Frame test = flat(2, 2, 0.5f);
    set(test, "G", 0, 0, 0.75f);
    EXPECT_EQ(compare(ref, test, at(0.25, 0.25)).verdict, Verdict::pass);
    Result r = compare(ref, test, at(0.2499, 0.2499));
    EXPECT_EQ(r.overall.failPixels, 1u);
    EXPECT_EQ(r.verdict, Verdict::fail);
}

// Reference 10 everywhere; pixel 0: R 10.5 (abs 0.5, relative 0.5 / 10.25 = 0.0488);
// pixel 1: G 10.05 (abs 0.05, relative ~0.00499); pixel 2: B 0 (abs 10, relative 2).
struct RelativePair {
    Frame reference = flat(4, 4, 10.0f);
    Frame test = flat(4, 4, 10.0f);
    RelativePair() {
        set(test, "R", 0, 0, 10.5f);
        set(test, "G", 1, 0, 10.05f);
        set(test, "B", 2, 0, 0.0f);
    }
    std::size_t failing(double fail, double failRelative) const {
        CompareOptions o;
        o.thresholds.fail = fail;
        o.thresholds.failRelative = failRelative;
        return compare(reference, test, o).overall.failPixels;
    }
};

TEST(CompareStats, RelativeThresholdIsSymmetricMeanRelativeError) {
    RelativePair p;
    EXPECT_EQ(p.failing(0.01, 0.0), 3u);
    EXPECT_EQ(p.failing(0.01, 0.04), 2u);    // 0.0488 and 2 are over 0.04
    EXPECT_EQ(p.failing(0.01, 0.048), 2u);   // 0.5 / 10.25; would be 1 with max(|a|,|b|)
    EXPECT_EQ(p.failing(0.01, 0.05), 1u);    // only the relative error of 2
    EXPECT_EQ(p.failing(0.01, 0.00498), 3u); // 0.05 / 10.025 = 0.004988 > 0.00498
    EXPECT_EQ(p.failing(0.01, 0.006), 2u);
    EXPECT_EQ(p.failing(0.01, 2.0), 0u);     // 2 is not over 2
    // Both tests must hold: over the relative threshold but under the absolute one.
    EXPECT_EQ(p.failing(1.0, 0.0), 1u);
}

TEST(CompareStats, RelativeAndAbsoluteMustHoldOnTheSameChannel) {
    // R: abs 0.5, relative 0.005; G: abs 0.002, relative 1. Neither channel is over both
    // 0.1 absolute and 0.1 relative, so the pixel does not fail (idiff agrees).
    Frame ref = flat(2, 2, 0.5f);
    Frame test = flat(2, 2, 0.5f);
    set(ref, "R", 0, 0, 100.0f);
    set(test, "R", 0, 0, 100.5f);
    set(ref, "G", 0, 0, 0.001f);
    set(test, "G", 0, 0, 0.003f);
    CompareOptions o;
    o.thresholds.fail = 0.1;
    o.thresholds.failRelative = 0.1;
    Result r = compare(ref, test, o);
    EXPECT_EQ(r.overall.failPixels, 0u);
    EXPECT_EQ(r.overall.warnPixels, 1u);  // warn stays at 1e-6, relative 0
}

TEST(CompareStats, WarnRelativeCountsWarnings) {
    RelativePair p;
    CompareOptions o;
    o.thresholds.warn = 0.01;
    o.thresholds.warnRelative = 0.04;
    o.thresholds.fail = 100;
    Result r = compare(p.reference, p.test, o);
    EXPECT_EQ(r.overall.warnPixels, 2u);
    EXPECT_EQ(r.verdict, Verdict::warn);
}

// 16 pixels, differences 0.2 at one pixel and 0.1 at another (0.0001 at a third).
struct ThreeDiffs {
    Frame reference = flat(4, 4, 0.5f);
    Frame test = flat(4, 4, 0.5f);
    ThreeDiffs() {
        set(test, "R", 1, 1, 0.625f);   // 0.125
        set(test, "B", 2, 2, 0.25f);    // 0.25
        set(test, "G", 3, 0, 0.50390625f);  // 2^-8
    }
    Result run(const Thresholds& t) const {
        CompareOptions o;
        o.thresholds = t;
        return compare(reference, test, o);
    }
};

Thresholds warnFail(double warn, double fail) {
    Thresholds t;
    t.warn = warn;
    t.fail = fail;
    return t;
}

TEST(CompareVerdict, WarnIsReportedWhenNothingFailed) {
    ThreeDiffs d;
    Result r = d.run(warnFail(0.001, 1.0));  // idiff 2.4.7 says PASS here
    EXPECT_EQ(r.overall.warnPixels, 3u);
    EXPECT_EQ(r.overall.failPixels, 0u);
    EXPECT_EQ(r.verdict, Verdict::warn);
    ASSERT_EQ(r.reasons.size(), 1u);
    EXPECT_EQ(r.reasons[0].level, Verdict::warn);
    EXPECT_NE(r.reasons[0].text.find("over --warn 0.001"), std::string::npos) << r.reasons[0].text;
    EXPECT_EQ(exitCode(r.verdict), 1);
}

TEST(CompareVerdict, FailPercentToleratesUpToItsShareAsAWarning) {
    ThreeDiffs d;
    Thresholds t = warnFail(0.05, 0.2);  // 1 of 16 pixels fails: 6.25%
    t.failPercent = 6.25;
    EXPECT_EQ(d.run(t).verdict, Verdict::warn);
    t.failPercent = 6.2;
    EXPECT_EQ(d.run(t).verdict, Verdict::fail);
}

TEST(CompareVerdict, WarnPercentToleratesWarnings) {
    ThreeDiffs d;
    Thresholds t = warnFail(0.05, 1.0);  // 2 of 16 warn: 12.5%
    t.warnPercent = 12.5;
    EXPECT_EQ(d.run(t).verdict, Verdict::pass);
    t.warnPercent = 12.4;
    EXPECT_EQ(d.run(t).verdict, Verdict::warn);
}

TEST(CompareVerdict, AllowFailuresToleratesACountAsAWarning) {
    ThreeDiffs d;
    Thresholds t = warnFail(0.05, 0.1);  // 2 pixels fail
    t.allowFailures = 1;
    EXPECT_EQ(d.run(t).verdict, Verdict::fail);
    t.allowFailures = 2;
    Result r = d.run(t);
    EXPECT_EQ(r.verdict, Verdict::warn);  // tolerated failures are never a silent pass
    EXPECT_NE(r.reasons[0].text.find("tolerated"), std::string::npos);
}

TEST(CompareVerdict, AllowFailuresNeverOverridesHardFail) {
    ThreeDiffs d;
    Thresholds t = warnFail(0.05, 0.1);
    t.allowFailures = 1000;
    t.hardFail = 0.2;  // the max error is 0.25
    Result r = d.run(t);
    EXPECT_EQ(r.verdict, Verdict::fail);
    EXPECT_NE(r.reasons[0].text.find("--hardfail"), std::string::npos);
    t.failPercent = 100;
    EXPECT_EQ(d.run(t).verdict, Verdict::fail);
    t.hardFail = 0.25;  // strict: 0.25 is not over 0.25
    EXPECT_EQ(d.run(t).verdict, Verdict::warn);
}

TEST(CompareVerdict, HardFailAppliesEvenWhenNoPixelIsOverFail) {
    ThreeDiffs d;
    Thresholds t = warnFail(1.0, 1.0);
    t.hardFail = 0.2;  // idiff 2.4.7 passes this: it only looks at -hardfail after a failure
    EXPECT_EQ(d.run(t).verdict, Verdict::fail);
}

TEST(CompareVerdict, HardWarnWarnsWithoutFailures) {
    ThreeDiffs d;
    Thresholds t = warnFail(1.0, 1.0);
    t.hardWarn = 0.2;
    EXPECT_EQ(d.run(t).verdict, Verdict::warn);
    t.hardWarn = 0.25;
    EXPECT_EQ(d.run(t).verdict, Verdict::pass);
}

TEST(CompareVerdict, NaNInTheTestFailsAndIsCountedAndLeftOut) {
    KnownPair pair;
    set(pair.test, "G", 3, 1, nan);
    set(pair.test, "R", 0, 3, nan);
    CompareOptions o = at(1.0, 1.0);
    Result r = compare(pair.reference, pair.test, o);
    EXPECT_EQ(r.overall.nonFinitePixels, 2u);
    EXPECT_EQ(r.overall.pixels, 14u);
    EXPECT_EQ(r.overall.size(), 16u);
    EXPECT_DOUBLE_EQ(*r.overall.mean, 0.75 / 42);  // the other 14 pixels' 42 values
    ASSERT_TRUE(r.overall.firstNonFinite);
    EXPECT_EQ(r.overall.firstNonFinite->x, 3);
    EXPECT_EQ(r.overall.firstNonFinite->y, 1);
    EXPECT_EQ(r.overall.firstNonFinite->channel, "G");
    EXPECT_FALSE(r.overall.firstNonFinite->inReference);
    EXPECT_EQ(r.verdict, Verdict::fail);
    EXPECT_NE(r.reasons[0].text.find("2 pixels hold NaN or infinity"), std::string::npos);
    EXPECT_EQ(exitCode(r.verdict), 2);
}

TEST(CompareVerdict, InfinityInTheReferenceFails) {
    Frame ref = flat(2, 2, 0.5f);
    set(ref, "B", 1, 1, std::numeric_limits<float>::infinity());
    Result r = compare(ref, flat(2, 2, 0.5f), at(1, 1));
    EXPECT_EQ(r.overall.nonFinitePixels, 1u);
    EXPECT_TRUE(r.overall.firstNonFinite->inReference);
    EXPECT_EQ(r.verdict, Verdict::fail);
}

TEST(CompareVerdict, NonFiniteValuesInChannelsNotComparedDoNotCount) {
    Frame ref = flat(2, 2, 0.5f, {"R", "G", "B", "Z"});
    Frame test = flat(2, 2, 0.5f, {"R", "G", "B", "Z"});
    set(test, "Z", 0, 0, nan);
    CompareOptions o;
    o.channels = {"R", "G", "B"};
    EXPECT_EQ(compare(ref, test, o).verdict, Verdict::pass);
    EXPECT_EQ(compare(ref, test).verdict, Verdict::fail);  // default: every common channel
}

TEST(CompareVerdict, AllNaNLeavesEveryStatisticUndefined) {
    Frame test = flat(2, 2, nan);
    Result r = compare(flat(2, 2, 0.5f), test);
    EXPECT_EQ(r.overall.pixels, 0u);
    EXPECT_FALSE(r.overall.mean);
    EXPECT_FALSE(r.overall.rms);
    EXPECT_FALSE(r.overall.psnr);
    EXPECT_FALSE(r.overall.p99);
    EXPECT_FALSE(r.overall.max);
    EXPECT_FALSE(r.overall.failPercent);
    EXPECT_EQ(r.verdict, Verdict::fail);
    EXPECT_FALSE(metricValue(r, "overall.mean"));
    EXPECT_EQ(metricValue(r, "overall.pixels"), 4.0);
}

TEST(CompareVerdict, ExitCodesAndAggregation) {
    EXPECT_EQ(exitCode(Verdict::pass), 0);
    EXPECT_EQ(exitCode(Verdict::warn), 1);
    EXPECT_EQ(exitCode(Verdict::fail), 2);
    EXPECT_EQ(worse(Verdict::pass, Verdict::warn), Verdict::warn);
    EXPECT_EQ(worse(Verdict::fail, Verdict::warn), Verdict::fail);
    EXPECT_EQ(worse(Verdict::pass, Verdict::pass), Verdict::pass);
}

TEST(CompareVerdict, BadThresholdsAreRejectedNamingTheOption) {
    auto messageFor = [](Thresholds t) -> std::string {
        CompareOptions o;
        o.thresholds = t;
        try {
            compare(flat(1, 1, 0), flat(1, 1, 0), o);
        } catch (const std::invalid_argument& e) {
            return e.what();
        }
        return "";
    };
    Thresholds t;
    t.fail = -1;
    EXPECT_NE(messageFor(t).find("--fail"), std::string::npos);
    t = {};
    t.warnRelative = std::nan("");
    EXPECT_NE(messageFor(t).find("--warnrelative"), std::string::npos);
    t = {};
    t.failPercent = 101;
    EXPECT_NE(messageFor(t).find("--failpercent"), std::string::npos);
    t = {};
    t.warn = inf;  // only the hard limits may be infinite
    EXPECT_NE(messageFor(t).find("--warn"), std::string::npos);
    t = {};
    t.hardFail = inf;
    EXPECT_EQ(messageFor(t), "");
}

TEST(CompareChannels, SizesThatDifferAreNotComparable) {
    try {
        compare(flat(640, 480, 0), flat(320, 240, 0));
        FAIL() << "no NotComparableError";
    } catch (const NotComparableError& e) {
        EXPECT_EQ(e.reason(), NotComparableError::Reason::size);
        EXPECT_EQ(e.referenceWidth(), 640);
        EXPECT_EQ(e.referenceHeight(), 480);
        EXPECT_EQ(e.testWidth(), 320);
        EXPECT_EQ(e.testHeight(), 240);
        EXPECT_STREQ(e.what(), "images differ in size: reference 640x480, test 320x240");
    }
}

TEST(CompareChannels, NoChannelInCommonIsNotComparable) {
    try {
        compare(flat(2, 2, 0, {"R", "G"}), flat(2, 2, 0, {"X", "Y"}));
        FAIL() << "no NotComparableError";
    } catch (const NotComparableError& e) {
        EXPECT_EQ(e.reason(), NotComparableError::Reason::channels);
        EXPECT_EQ(e.referenceChannels(), (Names{"R", "G"}));
        EXPECT_EQ(e.testChannels(), (Names{"X", "Y"}));
        EXPECT_STREQ(e.what(), "no channel in common: reference [R G], test [X Y]");
    }
}

TEST(CompareChannels, ARequestedChannelMissingFromOneFrameIsNotComparable) {
    CompareOptions o;
    o.channels = {"R", "A"};
    try {
        compare(flat(2, 2, 0, {"R", "G", "B", "A"}), flat(2, 2, 0), o);
        FAIL() << "no NotComparableError";
    } catch (const NotComparableError& e) {
        EXPECT_EQ(std::string(e.what()),
                  "channel A is missing from the test: reference [R G B A], test [R G B]");
    }
    o.channels = {"R", "R"};
    EXPECT_THROW(compare(flat(2, 2, 0), flat(2, 2, 0), o), std::invalid_argument);
}

TEST(CompareChannels, CommonChannelsByNameInIdiffOrder) {
    // Reference in EXR order (sorted); the report order puts R G B A first.
    Frame ref = flat(2, 2, 0, {"A", "B", "G", "R", "Z", "extra"});
    Frame test = flat(2, 2, 0, {"R", "G", "B", "A", "Z", "other"});
    Result r = compare(ref, test);
    EXPECT_EQ(r.channels, (Names{"R", "G", "B", "A", "Z"}));
    EXPECT_EQ(r.onlyInReference, (Names{"extra"}));
    EXPECT_EQ(r.onlyInTest, (Names{"other"}));
}

TEST(CompareChannels, RenderFramesCompareTheColorByDefault) {
    Frame ref = image::aov::makeRenderFrame(3, 3);
    Frame test = image::aov::makeRenderFrame(3, 3);
    set(test, "Z", 1, 1, 5.0f);  // depth differs: not a color error
    Result r = compare(ref, test);
    EXPECT_EQ(r.channels, (Names{"R", "G", "B"}));
    EXPECT_EQ(r.verdict, Verdict::pass);

    CompareOptions o;
    o.channels = {"Z", "R"};  // a requested list keeps its order
    Result z = compare(ref, test, o);
    EXPECT_EQ(z.channels, (Names{"Z", "R"}));
    EXPECT_EQ(z.overall.max->error, 5.0);
    EXPECT_EQ(z.verdict, Verdict::fail);
}

TEST(CompareMetrics, EveryNameIsKnownAndOverallValuesAreTheStatistics) {
    EXPECT_EQ(metricNames().size(), 67u);  // 5 classes x 7 statistics, 2 terms, 2 excesses, 7 region kinds x 4
    for (std::string_view name : metricNames()) EXPECT_TRUE(isMetricName(name)) << name;
    EXPECT_FALSE(isMetricName("overall.median"));
    KnownPair pair;
    Result r = compare(pair.reference, pair.test);
    EXPECT_EQ(metricValue(r, "overall.max"), 0.5);
    EXPECT_EQ(metricValue(r, "overall.mean"), r.overall.mean);
    EXPECT_EQ(metricValue(r, "overall.rms"), r.overall.rms);
    EXPECT_EQ(metricValue(r, "overall.p99"), r.overall.p99);
    EXPECT_EQ(metricValue(r, "overall.pixels"), 16.0);
    EXPECT_EQ(metricValue(r, "overall.fail_percent"), 12.5);
    EXPECT_FALSE(metricValue(r, "no.such"));
    // Plain RGB frames have no classes and no detectors: those metrics are undefined.
    EXPECT_FALSE(metricValue(r, "interior.max"));
    EXPECT_FALSE(metricValue(r, "interior.pixels"));
    EXPECT_FALSE(metricValue(r, "missed_highlight.count"));
}

TEST(CompareReports, TextHasIdiffsLinesAndTheVerdict) {
    KnownPair pair;
    std::string text = formatText(compare(pair.reference, pair.test), "ref.exr", "test.exr");
    EXPECT_EQ(text.rfind("Comparing \"ref.exr\" and \"test.exr\"\n", 0), 0u) << text;
    EXPECT_NE(text.find("\n  Mean error = 0.015625\n"), std::string::npos) << text;
    EXPECT_NE(text.find("\n  RMS error = 0.0806872\n"), std::string::npos) << text;
    EXPECT_NE(text.find("\n  Peak SNR = 21.8639\n"), std::string::npos) << text;
    EXPECT_NE(text.find("\n  Max error  = 0.5 @ (2, 2, B)  values are 0.5, 0.5, 0.5 vs 0.5, 0.5, 0\n"),
              std::string::npos)
        << text;
    EXPECT_NE(text.find("\n  2 pixels (12.5%) over 1e-06\n  2 pixels (12.5%) over 1e-06\n"),
              std::string::npos)
        << text;
    EXPECT_TRUE(text.ends_with("\nFAILURE\n")) << text;

    Frame same = flat(2, 2, 0.25f);
    std::string pass = formatText(compare(same, same), "a", "b");
    EXPECT_NE(pass.find("\n  Peak SNR = inf\n"), std::string::npos) << pass;
    EXPECT_NE(pass.find("\n  Max error  = 0\n"), std::string::npos) << pass;
    EXPECT_TRUE(pass.ends_with("\nPASS\n")) << pass;

    ThreeDiffs d;
    std::string warn = formatText(d.run(warnFail(0.001, 1.0)), "a", "b");
    EXPECT_TRUE(warn.ends_with("\nWARNING\n")) << warn;
}

std::filesystem::path tempPath(const std::string& name) {
    return std::filesystem::temp_directory_path() /
           ("shadecheck-compare-" + std::to_string(::getpid()) + "-" + name);
}

TEST(CompareReports, JsonIsVersionedAndWritesInfinityAsAString) {
    Frame same = flat(2, 2, 0.25f);
    nlohmann::json j = toJson(compare(same, same));
    EXPECT_EQ(j["schema"], "shadecheck.compare");
    EXPECT_EQ(j["version"], 1);
    EXPECT_EQ(j["overall"]["psnr"], "inf");
    EXPECT_EQ(j["overall"]["mean"], 0.0);
    EXPECT_EQ(j["thresholds"]["hard_fail"], "inf");
    EXPECT_TRUE(j["classes"].is_null());
    EXPECT_TRUE(j["detectors"].is_null());
    EXPECT_EQ(j["verdict"], "pass");

    KnownPair pair;
    Result r = compare(pair.reference, pair.test);
    std::filesystem::path path = tempPath("report.json");
    writeJson(r, path);
    std::ifstream in(path);
    nlohmann::json back = nlohmann::json::parse(in);
    std::filesystem::remove(path);
    EXPECT_EQ(back["verdict"], "fail");
    EXPECT_EQ(back["overall"]["max"]["channel"], "B");
    EXPECT_EQ(back["overall"]["max"]["x"], 2);
    EXPECT_EQ(back["overall"]["fail_pixels"], 2);
    EXPECT_EQ(back["overall"]["mean"].get<double>(), *r.overall.mean);
    EXPECT_EQ(back["channels"]["compared"], (Names{"R", "G", "B"}));
    ASSERT_EQ(back["reasons"].size(), 2u);  // over --fail, then over --warn
    EXPECT_EQ(back["reasons"][0]["level"], "fail");

    nlohmann::json empty = toJson(compare(flat(1, 1, 0.5f), flat(1, 1, nan)));
    EXPECT_TRUE(empty["overall"]["mean"].is_null());
    EXPECT_TRUE(empty["overall"]["max"].is_null());
    EXPECT_EQ(empty["overall"]["first_non_finite"]["value"], "nan");
}

TEST(CompareReadPair, ReadsBothAndReportsTheReferencesErrorFirst) {
    Frame ref = flat(3, 2, 0.25f);
    Frame test = flat(3, 2, 0.75f);
    std::filesystem::path a = tempPath("pair-ref.exr");
    std::filesystem::path b = tempPath("pair-test.exr");
    image::writeExr(ref, a);
    image::writeExr(test, b);
    FramePair pair = readPair(a, b);
    EXPECT_EQ(pair.reference.at("G", 2, 1), 0.25f);
    EXPECT_EQ(pair.test.at("G", 2, 1), 0.75f);

    std::filesystem::path missing = tempPath("no-such.exr");
    auto errorOf = [](const std::filesystem::path& r, const std::filesystem::path& t) -> std::string {
        try {
            readPair(r, t);
        } catch (const image::ImageError& e) {
            return e.path().string();
        }
        return "";
    };
    EXPECT_EQ(errorOf(missing, b), missing.string());
    EXPECT_EQ(errorOf(a, missing), missing.string());
    std::filesystem::path alsoMissing = tempPath("also-missing.exr");
    EXPECT_EQ(errorOf(missing, alsoMissing), missing.string());  // both bad: the reference's
    std::filesystem::remove(a);
    std::filesystem::remove(b);
}

// measureClass measures one class alone: every figure must be that class's figure of
// measureByClass, on frames with NaN, infinities, empty classes and sizes that fill no
// block or tile evenly, for any thread count.
TEST(CompareStats, MeasureClassIsMeasureByClassOfThatClass) {
    const std::pair<int, int> sizes[] = {{1, 1}, {3, 1}, {17, 13}, {257, 3}, {700, 400}};
    std::uint32_t state = 99;
    auto next = [&state] {
        state = state * 1664525u + 1013904223u;
        return state >> 8;
    };
    for (const auto& [width, height] : sizes) {
        Frame ref(width, height);
        Frame test(width, height);
        for (const char* c : {"R", "G", "B"}) {
            std::span<float> a = ref.addChannel(c);
            std::span<float> b = test.addChannel(c);
            for (std::size_t i = 0; i < a.size(); ++i) {
                a[i] = static_cast<float>(next()) / 16777216.0f;
                b[i] = next() % 3 == 0 ? a[i] : a[i] + std::ldexp(static_cast<float>(next() % 1000), -int(next() % 30));
                if (next() % 97 == 0) b[i] = next() % 2 ? nan : std::numeric_limits<float>::infinity();
            }
        }
        // Classes in runs, seam never used: an empty class.
        PixelClasses classes(ref.pixelCount());
        PixelClass current = PixelClass::interior;
        for (PixelClass& c : classes) {
            if (next() % 7 == 0) current = static_cast<PixelClass>(next() % 4);
            c = current;
        }
        const ChannelPlanes planes = planesOf(ref, test, {"R", "G", "B"});
        Thresholds thresholds;
        thresholds.warn = 1e-4;
        thresholds.fail = 1e-3;
        thresholds.failRelative = width % 2 ? 0.0 : 0.01;
        const auto all = measureByClass(planes, thresholds, classes, 1);
        for (unsigned threads : {1u, 2u, 3u}) {
            for (std::size_t c = 0; c < pixelClassCount; ++c) {
                const auto of = static_cast<PixelClass>(c);
                expectSameStats(measureClass(planes, thresholds, classes, of, threads), all[c],
                                std::to_string(width) + "x" + std::to_string(height) + " " + std::string(toString(of)) +
                                    ", " + std::to_string(threads) + " threads");
            }
        }
    }
}

// The histogram counts only the buckets a float difference can reach: its ends (the
// smallest step 2^-149, twice the largest float) must still be ranked as a sort ranks them.
TEST(CompareStats, P99AtTheEndsOfTheFloatRangeIsTheSortsValue) {
    const float tiny = std::numeric_limits<float>::denorm_min();
    const float huge = std::numeric_limits<float>::max();
    for (float step : {tiny, 3 * tiny, huge}) {
        Frame ref = flat(10, 10, 0.0f, {"R"});
        Frame test = flat(10, 10, 0.0f, {"R"});
        std::span<float> r = ref.channel("R");
        std::span<float> t = test.channel("R");
        std::vector<double> errors;
        for (std::size_t i = 0; i < r.size(); ++i) {
            // Mostly 0, some steps of `step`, some differences of twice it (-huge to huge).
            if (i % 3 == 0) t[i] = step;
            if (i % 7 == 0) {
                r[i] = -step;
                t[i] = step;
            }
            errors.push_back(std::fabs(static_cast<double>(t[i]) - static_cast<double>(r[i])));
        }
        std::sort(errors.begin(), errors.end());
        const ErrorStats s = compare(ref, test).overall;
        ASSERT_TRUE(s.p99) << s;
        EXPECT_EQ(*s.p99, errors[(99 * errors.size() + 99) / 100 - 1]) << step;
        EXPECT_EQ(s.max->error, 2.0 * static_cast<double>(step));
    }
}

TEST(CompareReports, DeterministicResultsForAnyThreadCount) {
    // 1024 x 512 is past the 2^18 pixels where the statistics go parallel, and errors
    // spread over eight decades make every double sum depend on its grouping: a merge in
    // the order threads finish, or an accumulator per thread, changes the figures.
    Frame ref(1024, 512);
    Frame test(1024, 512);
    for (const char* c : {"R", "G", "B"}) {
        std::span<float> a = ref.addChannel(c);
        std::span<float> b = test.addChannel(c);
        std::uint32_t state = 12345u;
        auto next = [&state] {  // a small LCG: values in [0, 1) with every mantissa bit used
            state = state * 1664525u + 1013904223u;
            return static_cast<float>(state >> 8) / 16777216.0f;
        };
        for (std::size_t i = 0; i < a.size(); ++i) {
            a[i] = next() * std::pow(10.0f, -static_cast<float>(i % 5));
            b[i] = a[i] + next() * std::pow(10.0f, -static_cast<float>(i % 8));
        }
    }
    CompareOptions options;
    options.threads = 1;
    const std::string alone = toJson(compare(ref, test, options)).dump();
    for (unsigned threads : {2u, 3u, 8u, 0u}) {
        options.threads = threads;
        EXPECT_EQ(toJson(compare(ref, test, options)).dump(), alone) << threads << " threads";
    }
}

}  // namespace
}  // namespace shadecheck::compare
