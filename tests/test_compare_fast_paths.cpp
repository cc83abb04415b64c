// Each fast path of compare/ against the plain path it replaces, bit for bit, on random
// render frames: blocky objects and triangles, smooth and noisy shading terms, NaN,
// extreme and denormal values, empty classes, 1x1 and odd sizes, 1 and 2 threads.
#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "compare/compare.h"
#include "compare/components.h"
#include "compare/detector.h"
#include "compare/error_stats.h"
#include "compare/faceting.h"
#include "compare/gradient_excess.h"
#include "compare/highlights.h"
#include "compare/light_pools.h"
#include "compare/pixel_classes.h"
#include "image/aov.h"
#include "report/json_report.h"
#include "support/same_stats.h"

namespace shadecheck::compare {
namespace {

using image::Frame;
using test_support::expectSameStats;
using test_support::sameBits;

// A small LCG: the same frames on every run.
struct Random {
    std::uint32_t state;
    std::uint32_t next() {
        state = state * 1664525u + 1013904223u;
        return state >> 8;
    }
    float unit() { return static_cast<float>(next()) / 16777216.0f; }
    bool chance(std::uint32_t inverse) { return next() % inverse == 0; }
};

const std::pair<int, int> sizes[] = {{1, 1}, {2, 1}, {1, 5}, {3, 3}, {17, 13}, {64, 1}, {257, 3}, {91, 67}};

// A render frame whose ids come in blocks of `cell` pixels (so that objects and
// triangles have neighbours of their own), its shading terms smooth with some noise and,
// with `extremes`, NaN, infinities, huge and denormal values sprinkled in.
Frame randomFrame(int width, int height, Random& random, int cell, bool extremes) {
    Frame f = image::aov::makeRenderFrame(width, height);
    auto plane = [&f](std::string_view name) { return f.channel(name); };
    const std::uint32_t objects = 1 + random.next() % 4;
    for (int y = 0; y < height; ++y) {
        for (int x = 0; x < width; ++x) {
            const std::size_t i = static_cast<std::size_t>(y) * width + x;
            const std::uint32_t block = static_cast<std::uint32_t>((x / cell) * 7919 + (y / cell) * 104729);
            plane(image::aov::coverage)[i] = (block + random.next() % 8) % 9 == 0 ? 0.0f : 1.0f;
            plane(image::aov::objectId)[i] = static_cast<float>((block / 3) % objects);
            plane(image::aov::primitiveId)[i] = static_cast<float>((block + (random.chance(17) ? 1 : 0)) % 23);
            plane(image::aov::depth)[i] = 1.0f + 0.01f * static_cast<float>(x + y) + (random.chance(40) ? 2.0f : 0.0f);
            const float smooth = 0.5f + 0.5f * std::sin(0.3f * static_cast<float>(x) + 0.2f * static_cast<float>(y));
            for (const auto& layer : {image::aov::color, image::aov::ambient, image::aov::diffuse, image::aov::specular}) {
                for (std::string_view c : layer) {
                    float v = smooth * (0.2f + random.unit()) + (random.chance(5) ? 0.2f * random.unit() : 0.0f);
                    if (extremes && random.chance(61)) {
                        const float special[] = {std::numeric_limits<float>::quiet_NaN(),
                                                 std::numeric_limits<float>::infinity(),
                                                 std::numeric_limits<float>::max(),
                                                 -std::numeric_limits<float>::max(),
                                                 std::numeric_limits<float>::denorm_min(),
                                                 -0.0f,
                                                 1e30f};
                        v = special[random.next() % 7];
                    }
                    plane(c)[i] = v;
                }
            }
            for (std::string_view c : image::aov::normal) plane(c)[i] = random.chance(3) ? 0.5f : 0.5f + 1e-2f * random.unit();
        }
    }
    return f;
}

// The test frame: the reference's ids mostly, its values near the reference's.
Frame perturbed(const Frame& reference, Random& random, bool extremes) {
    Frame f = reference;
    for (const std::string& name : f.channelNames()) {
        std::span<float> v = f.channel(name);
        const bool id = name == image::aov::objectId || name == image::aov::primitiveId || name == image::aov::coverage;
        for (float& value : v) {
            if (id) {
                if (random.chance(50)) value = name == image::aov::coverage ? 1.0f - value : value + 1.0f;
                continue;
            }
            if (random.chance(3)) continue;  // identical values: zero errors
            value += (random.unit() - 0.5f) * (random.chance(10) ? 0.5f : 1e-3f);
            if (extremes && random.chance(97)) value = random.chance(2) ? std::numeric_limits<float>::quiet_NaN() : 1e-40f;
        }
    }
    return f;
}

std::string describe(int width, int height, std::size_t trial) {
    return std::to_string(width) + "x" + std::to_string(height) + " trial " + std::to_string(trial);
}

// Classes in runs of random length (about meanRun pixels); with `skip`, that class never
// occurs (an empty one).
PixelClasses randomClasses(std::size_t pixels, Random& random, std::optional<PixelClass> skip,
                                      std::uint32_t meanRun = 6) {
    PixelClasses classes(pixels);
    PixelClass current = PixelClass::interior;
    for (PixelClass& c : classes) {
        if (random.chance(meanRun)) {
            do {
                current = static_cast<PixelClass>(random.next() % pixelClassCount);
            } while (skip && current == *skip);
        }
        c = current;
    }
    return classes;
}

// The classes with a background around each row's stretch of random bounds (some rows
// all background, some whole), so that the detectors' eligible stretches are not every
// row whole: the frame of a scene whose objects cover part of the image.
void surroundWithBackground(PixelClasses& classes, int width, Random& random) {
    const auto w = static_cast<std::size_t>(width);
    for (std::size_t row = 0; row < classes.size(); row += w) {
        std::size_t first = random.next() % (w + 1), last = random.next() % (w + 1);
        if (first > last) std::swap(first, last);
        if (random.chance(5)) first = last;      // a row of background only
        else if (random.chance(5)) first = 0, last = w;  // a row left as it was
        for (std::size_t x = 0; x < w; ++x) {
            if (x < first || x >= last) classes[row + x] = PixelClass::background;
        }
    }
}

// Over 2^18 pixels, where the statistics cut the frame into blocks on several threads;
// 1 to 5 channels (5: the loops over channels not unrolled), absolute and relative
// thresholds. The fast loops (measure, measureByClass) and the fused pass against the
// plain loops, each statistic separately.
TEST(FastPaths, StatisticsAreThoseOfThePlainLoops) {
    Random random{7};
    std::vector<std::pair<int, int>> all(std::begin(sizes), std::end(sizes));
    all.emplace_back(700, 400);
    const std::vector<std::string> channelSets[] = {
        {"R", "G", "B"}, {"R"}, {"G", "B"}, {"R", "G", "B", "diffuse.R"},
        {"R", "G", "B", "specular.G", "ambient.B"}};
    for (std::size_t trial = 0; trial < all.size() * 3; ++trial) {
        const auto [width, height] = all[trial % all.size()];
        Frame ref = randomFrame(width, height, random, 1 + static_cast<int>(trial % 5), trial % 2 == 0);
        Frame test = perturbed(ref, random, trial % 2 == 0);
        const std::vector<std::string>& channels = channelSets[trial % std::size(channelSets)];
        if (trial % 4 == 1 || trial % 4 == 2) {
            // Long stretches the frames share bit for bit (a background both leave black):
            // whole chunks of the fast walks where every d is 0, the first at the frame's
            // start; in some trials every pixel.
            const std::size_t n = ref.pixelCount();
            const std::size_t shared = trial % 8 == 1 ? n : n / 3;
            for (const std::string& name : ref.channelNames()) {
                const std::span<const float> from = ref.channel(name);
                const std::span<float> to = test.channel(name);
                std::copy(from.begin(), from.begin() + static_cast<std::ptrdiff_t>(shared), to.begin());
                const auto middle = static_cast<std::ptrdiff_t>(n / 2), length = static_cast<std::ptrdiff_t>(n / 5);
                std::copy(from.begin() + middle, from.begin() + middle + length, to.begin() + middle);
            }
        }
        if (trial % 2 == 1) {
            // The largest error twice in one pixel (G and B) and in three pixels, two of
            // them a few apart (in one stretch of a fast walk): ties go to the first
            // channel and the first pixel in scan order.
            const std::size_t n = ref.pixelCount();
            for (std::size_t i : {n / 2, std::min(n / 2 + 3, n - 1), n - 1}) {
                for (std::string_view c : {"G", "B"}) {
                    ref.channel(c)[i] = 0.5f;
                    test.channel(c)[i] = 4.5f;
                }
            }
        }
        const ChannelPlanes planes = planesOf(ref, test, channels);
        // Runs of about 6 and of about 40 pixels: the run ends found eight classes at a time.
        const PixelClasses classes =
            randomClasses(ref.pixelCount(), random, trial % 3 == 0 ? std::optional(PixelClass::seam) : std::nullopt,
                          trial % 2 == 0 ? 6 : 40);
        Thresholds thresholds;
        thresholds.warn = trial % 5 == 2 ? 0.0 : 1e-4;
        thresholds.fail = 1e-2;
        // Relative thresholds in two of the three trials with ties (the third's ties then
        // go through the walks that take absolute thresholds a stretch at a time).
        thresholds.warnRelative = trial % 6 == 1 ? 0.01 : 0.0;
        thresholds.failRelative = trial % 6 == 3 ? 0.1 : 0.0;
        const ErrorStats overall = measurePlain(planes, thresholds, 1);
        const auto byClass = measureByClassPlain(planes, thresholds, classes, 1);
        for (unsigned threads : {1u, 2u}) {
            const std::string where = describe(width, height, trial) + ", " + std::to_string(channels.size()) +
                                      " channels, " + std::to_string(threads) + " threads";
            expectSameStats(measure(planes, thresholds, threads), overall, where + " measure");
            const auto fastByClass = measureByClass(planes, thresholds, classes, threads);
            const OverallAndClasses fused = measureOverallAndByClass(planes, thresholds, classes, threads);
            expectSameStats(fused.overall, overall, where + " fused overall");
            for (std::size_t c = 0; c < pixelClassCount; ++c) {
                const std::string name(toString(static_cast<PixelClass>(c)));
                expectSameStats(fastByClass[c], byClass[c], where + " " + name);
                expectSameStats(fused.byClass[c], byClass[c], where + " fused " + name);
                expectSameStats(measureClass(planes, thresholds, classes, static_cast<PixelClass>(c), threads), byClass[c],
                                where + " only " + name);
            }
        }
    }
}

// The nearest-rank p99 of each class, from a sort of its pixels' errors: a reference
// that shares nothing with the histogram and its pass 2.
TEST(FastPaths, P99OfEveryClassIsTheSortsValue) {
    Random random{23};
    for (std::size_t trial = 0; trial < std::size(sizes) * 2; ++trial) {
        const auto [width, height] = sizes[trial % std::size(sizes)];
        const Frame ref = randomFrame(width, height, random, 2, trial % 2 == 0);
        const Frame test = perturbed(ref, random, trial % 2 == 0);
        const ChannelPlanes planes = planesOf(ref, test, {"R", "G", "B"});
        const PixelClasses classes = randomClasses(ref.pixelCount(), random, std::nullopt);
        std::vector<std::vector<double>> errors(pixelClassCount + 1);  // the classes, then every pixel
        for (std::size_t i = 0; i < classes.size(); ++i) {
            double e = 0.0;
            bool finite = true;
            for (std::size_t c = 0; c < 3; ++c) {
                finite = finite && std::isfinite(planes.reference[c][i]) && std::isfinite(planes.test[c][i]);
                e = std::max(e, std::fabs(static_cast<double>(planes.test[c][i]) - planes.reference[c][i]));
            }
            if (!finite) continue;
            errors[static_cast<std::size_t>(classes[i])].push_back(e);
            errors[pixelClassCount].push_back(e);
        }
        auto p99 = [](std::vector<double> values) -> std::optional<double> {
            if (values.empty()) return std::nullopt;
            std::sort(values.begin(), values.end());
            return values[(99 * values.size() + 99) / 100 - 1];
        };
        for (unsigned threads : {1u, 2u}) {
            const OverallAndClasses fused = measureOverallAndByClass(planes, Thresholds{}, classes, threads);
            const std::string where = describe(width, height, trial) + ", " + std::to_string(threads) + " threads";
            EXPECT_TRUE(sameBits(fused.overall.p99, p99(errors[pixelClassCount]))) << where;
            EXPECT_TRUE(sameBits(measure(planes, Thresholds{}, threads).p99, p99(errors[pixelClassCount]))) << where;
            for (std::size_t c = 0; c < pixelClassCount; ++c) {
                EXPECT_TRUE(sameBits(fused.byClass[c].p99, p99(errors[c]))) << where << " class " << c;
                const ErrorStats one = measureClass(planes, Thresholds{}, classes, static_cast<PixelClass>(c), threads);
                EXPECT_TRUE(sameBits(one.p99, p99(errors[c]))) << where << " class " << c;
            }
        }
    }
}

// Boundaries of both frames marked side by side, the classes decided in one, two or
// three parts (an odd split of every size), on frames covered throughout and on objects
// amid a background: the plain classes.
TEST(FastPaths, ClassesOnTwoThreadsAreThePlainClasses) {
    Random random{29};
    for (std::size_t trial = 0; trial < std::size(sizes) * 2; ++trial) {
        const auto [width, height] = sizes[trial % std::size(sizes)];
        Frame ref = randomFrame(width, height, random, 1 + static_cast<int>(trial % 3), trial % 2 == 0);
        Frame test = perturbed(ref, random, trial % 2 == 0);
        if (trial % 3 != 0) {
            // Objects amid a background: each frame uncovered around a stretch of each row
            // (its own stretches), the ids under A = 0 left as they were.
            for (Frame* frame : {&ref, &test}) {
                PixelClasses stretches(frame->pixelCount(), PixelClass::interior);
                surroundWithBackground(stretches, width, random);
                std::span<float> a = frame->channel(image::aov::coverage);
                for (std::size_t i = 0; i < a.size(); ++i) {
                    if (stretches[i] == PixelClass::background) a[i] = 0.0f;
                }
            }
        }
        for (SurfaceMatch match : {SurfaceMatch::sameMesh, SurfaceMatch::trueSurface}) {
            for (unsigned threads : {1u, 2u, 3u}) {
                EXPECT_EQ(classifyPixels(ref, test, match, threads), classifyPixelsPlain(ref, test, match))
                    << describe(width, height, trial) << ", " << threads << " threads";
            }
        }
        // Every pixel background in one frame, covered at random in the other: no class
        // is interior, which a pixel no part decided would still read as.
        Frame empty = ref;
        for (float& a : empty.channel(image::aov::coverage)) a = 0.0f;
        for (SurfaceMatch match : {SurfaceMatch::sameMesh, SurfaceMatch::trueSurface}) {
            for (unsigned threads : {2u, 3u}) {
                EXPECT_EQ(classifyPixels(empty, test, match, threads), classifyPixelsPlain(empty, test, match))
                    << describe(width, height, trial) << ", " << threads << " threads, empty reference";
            }
        }
    }
    // Every bound of the covered columns, around the eight-column words: row k of both
    // frames covered on a run of one to three columns from column k, the same in both,
    // their ids and depths those of random frames.
    for (int width : {9, 17, 26}) {
        const int height = width + 1;
        Frame ref = randomFrame(width, height, random, 2, false);
        Frame test = perturbed(ref, random, false);
        for (Frame* frame : {&ref, &test}) {
            std::span<float> a = frame->channel(image::aov::coverage);
            for (int k = 0; k < height; ++k) {
                for (int x = 0; x < width; ++x) a[static_cast<std::size_t>(k) * width + x] = x >= k && x <= k + k % 3;
            }
        }
        for (unsigned threads : {1u, 2u}) {
            EXPECT_EQ(classifyPixels(ref, test, SurfaceMatch::trueSurface, threads),
                      classifyPixelsPlain(ref, test, SurfaceMatch::trueSurface))
                << width << " columns, " << threads << " threads";
        }
    }
}

TEST(FastPaths, LargestExcessSkippingIsTheFullWalk) {
    Random random{11};
    for (std::size_t trial = 0; trial < std::size(sizes) * 3; ++trial) {
        const auto [width, height] = sizes[trial % std::size(sizes)];
        const bool extremes = trial % 3 == 0;
        Frame ref = randomFrame(width, height, random, 1 + static_cast<int>(trial % 4), extremes);
        const Frame test = perturbed(ref, random, extremes);
        if (trial % 3 == 1) {
            // Infinite and NaN specular terms beside finite colours: the allowance's own guards.
            std::span<float> specular = ref.channel(image::aov::specular[trial % 2]);
            for (std::size_t i = 0; i < specular.size(); i += 5) {
                specular[i] = i % 3 == 0 ? std::numeric_limits<float>::quiet_NaN() : std::numeric_limits<float>::infinity();
            }
        }
        const ChannelPlanes planes = planesOf(ref, test, {"R", "G", "B"});
        const PixelClasses classes = randomClasses(ref.pixelCount(), random, std::nullopt);
        std::vector<std::uint8_t> judged(ref.pixelCount());
        for (std::uint8_t& j : judged) j = random.chance(3) ? 0 : 1;
        for (double relative : {0.0, 1e-3, 0.5}) {
            const std::vector<float> allowance = specularAllowance(ref, relative);
            const SpecularAllowance inPlace(ref, relative);
            for (PixelClass of : {PixelClass::interior, PixelClass::seam, PixelClass::edge}) {
                for (bool useJudged : {false, true}) {
                    const std::span<const std::uint8_t> mask = useJudged ? std::span<const std::uint8_t>(judged)
                                                                         : std::span<const std::uint8_t>();
                    const std::optional<double> plain = largestExcessPlain(planes, classes, of, mask, allowance);
                    const std::string where = describe(width, height, trial) + " " + std::string(toString(of));
                    EXPECT_TRUE(sameBits(largestExcess(planes, classes, of, mask, allowance), plain)) << where;
                    EXPECT_TRUE(sameBits(largestExcess(planes, classes, of, mask, inPlace), plain)) << where;
                }
            }
        }
    }
}

// The frames' classes as classifyPixels decides them, or random ones (eligible pixels on
// any object, NaN-free ids as the classes of real frames guarantee).
TEST(FastPaths, PoolMasksOfAllObjectsAtOnceAreThoseObjectByObject) {
    Random random{13};
    DetectorOptions options;
    for (std::size_t trial = 0; trial < std::size(sizes) * 4; ++trial) {
        const auto [width, height] = sizes[trial % std::size(sizes)];
        const bool extremes = trial % 4 == 3;
        const Frame ref = randomFrame(width, height, random, 1 + static_cast<int>(trial % 6), extremes);
        const Frame test = perturbed(ref, random, extremes);
        PixelClasses classes = trial % 2 == 0 ? classifyPixels(ref, test, SurfaceMatch::trueSurface)
                                                         : randomClasses(ref.pixelCount(), random, std::nullopt);
        if (trial % 3 != 0) surroundWithBackground(classes, width, random);
        const DetectorInput input = makeDetectorInput(ref, test, classes);
        for (double threshold : {0.01, 0.05, 0.2}) {
            options.poolThreshold = threshold;
            const PoolMasks both = poolMasks(input, options);
            for (bool missed : {true, false}) {
                const Luminance& present = missed ? input.referenceDiffuse : input.testDiffuse;
                const Luminance& absent = missed ? input.testDiffuse : input.referenceDiffuse;
                const PixelBuffer<std::uint8_t>& fast = missed ? both.missed : both.smeared;
                const PixelBuffer<std::uint8_t> plain = poolMaskPlain(input, options, present, absent);
                EXPECT_TRUE(std::equal(fast.begin(), fast.end(), plain.begin(), plain.end()))
                    << describe(width, height, trial) << " threshold " << threshold << (missed ? " missed" : " smeared");
            }
        }
    }
}

// Faceting judged only across the test's primitive boundaries: the flags of every pair
// judged, on frames whose triangles are blocks of 1 to 4 pixels (steps at most pairs).
TEST(FastPaths, FacetsOnPrimitiveBoundariesAreThoseOfEveryPair) {
    Random random{43};
    DetectorOptions options;
    std::size_t flagged = 0;
    for (std::size_t trial = 0; trial < std::size(sizes) * 3; ++trial) {
        const auto [width, height] = sizes[trial % std::size(sizes)];
        const bool extremes = trial % 3 == 2;
        const Frame ref = randomFrame(width, height, random, 1 + static_cast<int>(trial % 4), extremes);
        const Frame test = perturbed(ref, random, extremes);
        PixelClasses classes = trial % 2 == 0 ? classifyPixels(ref, test, SurfaceMatch::trueSurface)
                                                         : randomClasses(ref.pixelCount(), random, std::nullopt);
        if (trial % 3 != 1) surroundWithBackground(classes, width, random);
        const DetectorInput input = makeDetectorInput(ref, test, classes);
        for (double step : {0.001, 0.02, 0.2}) {
            options.facetStep = step;
            const PixelBuffer<std::uint8_t> plain = facetMask(input, options, true);
            EXPECT_EQ(facetMask(input, options), plain) << describe(width, height, trial) << " step " << step;
            flagged += static_cast<std::size_t>(std::count(plain.begin(), plain.end(), 1));
        }
    }
    EXPECT_GT(flagged, 0u);  // the frames do facet
}

// Each row's eligible stretch, found eight classes at a time from both ends: from its
// first eligible pixel to one past its last, empty where it has none; widths around the
// word's eight, rows of every kind.
TEST(FastPaths, EligibleStretchesHoldEveryEligiblePixel) {
    Random random{47};
    for (int width : {1, 2, 7, 8, 9, 16, 17, 64, 101}) {
        for (std::size_t trial = 0; trial < 6; ++trial) {
            int height = 1 + static_cast<int>(trial % 4) * 5;
            const auto w = static_cast<std::size_t>(width);
            PixelClasses classes = randomClasses(w * height, random, std::nullopt, 1 + trial % 3 * 20);
            if (trial % 2 == 1) surroundWithBackground(classes, width, random);
            if (trial == 5) {
                // Every bound once: row k's eligible pixels are k and those from width - k on,
                // background or coverage around them.
                height = width + 1;
                classes.assign(w * static_cast<std::size_t>(height), PixelClass::background);
                for (std::size_t k = 0; k <= w; ++k) {
                    for (std::size_t x = 0; x < w; ++x) {
                        if (x % 3 == 0) classes[k * w + x] = PixelClass::coverage;
                        if (x == k || x + k >= w) classes[k * w + x] = static_cast<PixelClass>(k % 2 == 0 ? 0 : 4);
                    }
                }
            }
            const std::vector<RowStretch> found = eligibleStretches(classes, width, height);
            ASSERT_EQ(found.size(), static_cast<std::size_t>(height));
            for (std::size_t y = 0; y < found.size(); ++y) {
                RowStretch plain{y * w, y * w};
                bool any = false;
                for (std::size_t i = y * w; i < (y + 1) * w; ++i) {
                    if (!DetectorInput::eligibleClass(classes[i])) continue;
                    if (!any) plain.begin = i;
                    plain.end = i + 1;
                    any = true;
                }
                if (!any) plain.end = plain.begin;
                EXPECT_TRUE(found[y] == plain) << width << "x" << height << " trial " << trial << " row " << y
                                               << ": " << found[y].begin << "-" << found[y].end << ", plain "
                                               << plain.begin << "-" << plain.end;
            }
        }
    }
}

// The detectors whose masks are made within the eligible stretches (highlights, light
// pools, faceting, the traced effects): the regions they find when every row is walked
// whole, on frames with and without a background around the objects.
TEST(FastPaths, DetectorsInTheEligibleStretchesAreThoseOfWholeRows) {
    Random random{53};
    auto json = [](const DetectorResult& found) {
        Result r;
        r.artifacts = Artifacts{found, {}, {}, {}, {}};
        return report::toJson(r).dump();
    };
    std::array<std::size_t, 7> regions{};  // per detector, below
    for (std::size_t trial = 0; trial < std::size(sizes) * 3; ++trial) {
        const auto [width, height] = sizes[trial % std::size(sizes)];
        const bool extremes = trial % 3 == 2;
        const Frame ref = randomFrame(width, height, random, 1 + static_cast<int>(trial % 4), extremes);
        Frame test = perturbed(ref, random, extremes);
        // Something for each detector to find: in blocks of 3x3 pixels, a highlight or pool
        // dimmed or brightened; across the test's triangles, a step of color.
        for (int y = 0; y < height; ++y) {
            for (int x = 0; x < width; ++x) {
                const std::size_t i = static_cast<std::size_t>(y) * width + x;
                const std::uint32_t block = static_cast<std::uint32_t>((x / 3) * 31 + (y / 3) * 17);
                for (const auto& [layer, salt] :
                     {std::pair{image::aov::specular, 0u}, std::pair{image::aov::diffuse, 1u}}) {
                    const float scale = (block + salt) % 4 == 0 ? 0.1f : (block + salt) % 4 == 1 ? 3.0f : 1.0f;
                    for (std::string_view c : layer) test.channel(c)[i] *= scale;
                }
                const int primitive = static_cast<int>(test.channel(image::aov::primitiveId)[i]);
                const float step = 0.05f * static_cast<float>(primitive % 3);
                for (std::string_view c : image::aov::color) test.channel(c)[i] += step;
            }
        }
        PixelClasses classes = classifyPixels(ref, test, SurfaceMatch::trueSurface);
        if (trial % 3 != 0) surroundWithBackground(classes, width, random);
        const DetectorInput input = makeDetectorInput(ref, test, classes);
        DetectorInput whole = input;
        whole.eligibleRows = wholeRows(width, height);
        DetectorOptions options;
        options.minRegionPixels = 1;
        options.highlightThreshold = 0.3;
        options.poolThreshold = 0.01;
        options.facetStep = 0.001;
        const LightPools pools = detectLightPools(input, options), poolsWhole = detectLightPools(whole, options);
        const std::array<std::pair<DetectorResult, DetectorResult>, regions.size()> pairs = {{
            {detectMissedHighlights(input, options), detectMissedHighlights(whole, options)},
            {detectSmearedHighlights(input, options), detectSmearedHighlights(whole, options)},
            {pools.missed, poolsWhole.missed},
            {pools.smeared, poolsWhole.smeared},
            {detectFaceting(input, options), detectFaceting(whole, options)},
            {detectShadows(input, options), detectShadows(whole, options)},
            {detectReflections(input, options), detectReflections(whole, options)},
        }};
        for (std::size_t k = 0; k < pairs.size(); ++k) {
            EXPECT_EQ(json(pairs[k].first), json(pairs[k].second))
                << describe(width, height, trial) << " detector " << k;
            regions[k] += pairs[k].second.count();
        }
    }
    for (std::size_t k = 0; k < regions.size(); ++k) {
        EXPECT_GT(regions[k], 0u) << "detector " << k << " finds nothing here";
    }
}

// The detectors return an empty result without labelling when their mask is empty or
// no component is kept: exactly what regionsOf gives for those.
TEST(FastPaths, RegionsOfNothingAreTheEmptyResult) {
    Random random{31};
    const Frame ref = randomFrame(17, 13, random, 3, false);
    const Frame test = perturbed(ref, random, false);
    const PixelClasses classes = classifyPixels(ref, test, SurfaceMatch::trueSurface);
    const DetectorInput input = makeDetectorInput(ref, test, classes);
    const DetectorOptions options;
    const std::vector<std::uint8_t> empty(ref.pixelCount(), 0);
    std::vector<std::uint8_t> some(ref.pixelCount(), 0);
    for (std::size_t i = 0; i < some.size(); i += 3) some[i] = 1;
    const Components components = connectedComponents(some, ref.width(), ref.height());
    ASSERT_GT(components.count, 0);
    const std::vector<std::uint8_t> noneKept(static_cast<std::size_t>(components.count), 0);
    for (const DetectorResult& found : {regionsOf(empty, input, options),
                                        regionsOf(empty, input, options, input.referenceDiffuse, input.testDiffuse),
                                        regionsOf(components, noneKept, input, options, input.referenceSpecular,
                                                  input.testSpecular)}) {
        Result withRegions;
        withRegions.artifacts = Artifacts{found, {}, {}, {}, {}};
        Result withNothing;
        withNothing.artifacts = Artifacts{};
        EXPECT_EQ(report::toJson(withRegions).dump(), report::toJson(withNothing).dump());
        EXPECT_TRUE(found.regions.empty());
        EXPECT_EQ(found.pixels, 0u);
        EXPECT_EQ(found.ignoredRegions, 0u);
        EXPECT_EQ(found.ignoredPixels, 0u);
        EXPECT_EQ(std::bit_cast<std::uint64_t>(found.energyLost), std::bit_cast<std::uint64_t>(0.0));
        EXPECT_EQ(std::bit_cast<std::uint64_t>(found.energyAdded), std::bit_cast<std::uint64_t>(0.0));
    }
}

// The set bytes eight at a time: the visits of a test of every byte, for masks from empty
// to full and sizes that end inside a word.
TEST(FastPaths, ForEachSetVisitsEverySetByteInOrder) {
    Random random{37};
    for (std::size_t n : {0u, 1u, 7u, 8u, 9u, 63u, 640u, 1001u}) {
        for (std::uint32_t density : {1u, 2u, 9u, 200u, 0u}) {
            std::vector<std::uint8_t> mask(n);
            for (std::uint8_t& m : mask) m = density != 0 && random.chance(density) ? static_cast<std::uint8_t>(1 + random.next() % 255) : 0;
            std::vector<std::size_t> plain, fast;
            for (std::size_t i = 0; i < n; ++i) {
                if (mask[i]) plain.push_back(i);
            }
            forEachSet(mask, [&fast](std::size_t i) { fast.push_back(i); });
            EXPECT_EQ(fast, plain) << n << " bytes, density 1/" << density;
        }
    }
}

// Regions walked over the mask's set pixels: those of the walk over every label.
TEST(FastPaths, RegionsFromTheMaskAreThoseFromTheLabels) {
    Random random{41};
    for (std::size_t trial = 0; trial < std::size(sizes) * 2; ++trial) {
        const auto [width, height] = sizes[trial % std::size(sizes)];
        const Frame ref = randomFrame(width, height, random, 1 + static_cast<int>(trial % 3), trial % 2 == 1);
        const Frame test = perturbed(ref, random, trial % 2 == 1);
        const PixelClasses classes = classifyPixels(ref, test, SurfaceMatch::trueSurface);
        DetectorInput input = makeDetectorInput(ref, test, classes);
        input.eligibleRows = wholeRows(width, height);  // the mask below is set anywhere
        DetectorOptions options;
        options.minRegionPixels = 1 + trial % 3;
        std::vector<std::uint8_t> mask(ref.pixelCount());
        for (std::uint8_t& m : mask) m = random.chance(3) ? 1 : 0;
        const Components components = connectedComponents(mask, width, height);
        std::vector<std::uint8_t> kept(static_cast<std::size_t>(components.count));
        for (std::uint8_t& k : kept) k = random.chance(4) ? 0 : 1;
        auto json = [](const DetectorResult& found) {
            Result r;
            r.artifacts = Artifacts{found, {}, {}, {}, {}};
            return report::toJson(r).dump();
        };
        const DetectorResult byLabels =
            regionsOf(components, kept, input, options, input.referenceSpecular, input.testSpecular);
        EXPECT_EQ(json(regionsOf(components, kept, mask, input, options, input.referenceSpecular, input.testSpecular)),
                  json(byLabels))
            << describe(width, height, trial);
        // Each region's primitives: every covered pixel's ids in either frame, sorted and
        // unique (regionsOf skips repeats as it goes).
        std::vector<std::vector<PrimitiveId>> ids(kept.size());
        std::vector<std::size_t> count(kept.size(), 0);
        for (std::size_t i = 0; i < mask.size(); ++i) {
            const int label = components.labels[i];
            if (label < 0) continue;
            ++count[static_cast<std::size_t>(label)];
            for (const Frame* frame : {&ref, &test}) {
                if (frame->channel(image::aov::coverage)[i] < 0.5f) continue;
                ids[static_cast<std::size_t>(label)].push_back(
                    {static_cast<int>(frame->channel(image::aov::objectId)[i]),
                     static_cast<int>(frame->channel(image::aov::primitiveId)[i])});
            }
        }
        std::size_t region = 0;
        for (std::size_t l = 0; l < kept.size(); ++l) {
            if (!kept[l] || count[l] < options.minRegionPixels) continue;
            std::sort(ids[l].begin(), ids[l].end());
            ids[l].erase(std::unique(ids[l].begin(), ids[l].end()), ids[l].end());
            ASSERT_LT(region, byLabels.regions.size());
            EXPECT_TRUE(byLabels.regions[region++].primitives == ids[l]) << describe(width, height, trial) << " label " << l;
        }
        EXPECT_EQ(region, byLabels.regions.size());
        const std::vector<std::uint8_t> all(kept.size(), 1);
        EXPECT_EQ(json(regionsOf(mask, input, options)),
                  json(regionsOf(components, all, input, options, input.referenceSpecular, input.testSpecular)))
            << describe(width, height, trial);
    }
}

// Labels written at the set pixels only: there, those of the labelling of every pixel.
TEST(FastPaths, ComponentsOfTheSetAreTheComponents) {
    Random random{47};
    for (const auto& [width, height] : sizes) {
        const std::size_t n = static_cast<std::size_t>(width) * height;
        for (std::uint32_t density : {2u, 3u, 50u}) {
            std::vector<std::uint8_t> mask(n);
            std::vector<float> group(n);
            for (std::size_t i = 0; i < n; ++i) {
                mask[i] = random.chance(density) ? 1 : 0;
                group[i] = static_cast<float>(((i % width) / 3 + (i / width) / 2) % 3);
            }
            // Also within rows' stretches (eligibleStretches of classes set around random
            // stretches), the mask cleared outside them.
            PixelClasses classes(n, PixelClass::interior);
            surroundWithBackground(classes, width, random);
            const std::vector<RowStretch> rows = eligibleStretches(classes, width, height);
            std::vector<std::uint8_t> within = mask;
            for (std::size_t i = 0; i < n; ++i) within[i] &= classes[i] == PixelClass::interior;
            for (bool byGroup : {false, true}) {
                const Components every = byGroup ? connectedComponents(mask, group, width, height)
                                                 : connectedComponents(mask, width, height);
                const Components set = byGroup ? componentsOfSet(mask, group, width, height)
                                               : componentsOfSet(mask, width, height);
                EXPECT_EQ(set.count, every.count) << width << "x" << height;
                for (std::size_t i = 0; i < n; ++i) {
                    if (!mask[i]) continue;
                    EXPECT_EQ(set.labels[i], every.labels[i]) << width << "x" << height << " pixel " << i;
                }
                const Components everyWithin = byGroup ? connectedComponents(within, group, width, height)
                                                       : connectedComponents(within, width, height);
                const Components setWithin = byGroup ? componentsOfSet(within, group, rows, width, height)
                                                     : componentsOfSet(within, rows, width, height);
                EXPECT_EQ(setWithin.count, everyWithin.count) << width << "x" << height << " within stretches";
                for (std::size_t i = 0; i < n; ++i) {
                    if (!within[i]) continue;
                    EXPECT_EQ(setWithin.labels[i], everyWithin.labels[i])
                        << width << "x" << height << " pixel " << i << " within stretches";
                }
                std::vector<std::size_t> visited, plain;
                forEachSet(within, rows, [&visited](std::size_t i) { visited.push_back(i); });
                for (std::size_t i = 0; i < n; ++i) {
                    if (within[i]) plain.push_back(i);
                }
                EXPECT_EQ(visited, plain) << width << "x" << height;
                EXPECT_EQ(anySet(within, rows), !plain.empty()) << width << "x" << height;
            }
        }
    }
}

// Per object, the grouped components are the components of that object's own mask.
TEST(FastPaths, GroupedComponentsAreEachGroupsComponents) {
    Random random{17};
    for (const auto& [width, height] : sizes) {
        const std::size_t n = static_cast<std::size_t>(width) * height;
        std::vector<std::uint8_t> mask(n);
        std::vector<float> group(n);
        for (std::size_t i = 0; i < n; ++i) {
            mask[i] = random.chance(3) ? 0 : 1;
            group[i] = static_cast<float>(((i % width) / 3 + (i / width) / 2) % 3);
        }
        const Components grouped = connectedComponents(mask, group, width, height);
        for (float g : {0.0f, 1.0f, 2.0f}) {
            std::vector<std::uint8_t> own(n);
            for (std::size_t i = 0; i < n; ++i) own[i] = mask[i] && group[i] == g;
            const Components alone = connectedComponents(own, width, height);
            // The same partition of the group's pixels: labels map one to one, and no
            // grouped component reaches outside the group.
            std::vector<int> toGrouped(static_cast<std::size_t>(alone.count), -1);
            std::vector<int> toAlone(static_cast<std::size_t>(grouped.count), -1);
            for (std::size_t i = 0; i < n; ++i) {
                if (alone.labels[i] < 0) continue;
                int& seen = toGrouped[static_cast<std::size_t>(alone.labels[i])];
                if (seen < 0) seen = grouped.labels[i];
                EXPECT_EQ(grouped.labels[i], seen) << width << "x" << height << " pixel " << i;
                int& back = toAlone[static_cast<std::size_t>(grouped.labels[i])];
                if (back < 0) back = alone.labels[i];
                EXPECT_EQ(alone.labels[i], back) << width << "x" << height << " pixel " << i;
            }
            for (std::size_t i = 0; i < n; ++i) {
                if (grouped.labels[i] >= 0 && toAlone[static_cast<std::size_t>(grouped.labels[i])] >= 0) {
                    EXPECT_EQ(group[i], g) << width << "x" << height << " pixel " << i;
                }
            }
            for (std::size_t i = 0; i < n; ++i) {
                if (group[i] == g) {
                    EXPECT_EQ(grouped.labels[i] >= 0, alone.labels[i] >= 0);
                }
            }
        }
    }
}

// The whole comparison on one and on two threads (the statistics and the detectors then
// run side by side): the same Result, every figure, region and class.
TEST(FastPaths, CompareGivesTheSameResultOnOneAndTwoThreads) {
    Random random{19};
    for (std::size_t trial = 0; trial < std::size(sizes); ++trial) {
        const auto [width, height] = sizes[trial];
        const Frame ref = randomFrame(width, height, random, 2 + static_cast<int>(trial % 4), trial % 2 == 1);
        const Frame test = perturbed(ref, random, trial % 2 == 1);
        for (SurfaceMatch match : {SurfaceMatch::sameMesh, SurfaceMatch::trueSurface}) {
            CompareOptions options;
            options.surfaces = match;
            options.specularRelativeError = 1e-4;
            options.threads = 1;
            const std::string alone = report::toJson(compare(ref, test, options)).dump();
            options.threads = 2;
            EXPECT_EQ(report::toJson(compare(ref, test, options)).dump(), alone) << describe(width, height, trial);
        }
    }
}

}  // namespace
}  // namespace shadecheck::compare
