// Tests of the artifact detectors (missed and smeared highlights, faceting) and of the
// connected components under them, on synthetic render frames with known artifacts.
#include <bit>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <string>
#include <tuple>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "compare/compare.h"
#include "compare/components.h"
#include "compare/detector.h"
#include "compare/pixel_classes.h"
#include "compare/metrics.h"
#include "image/aov.h"
#include "report/json_report.h"
#include "report/text_report.h"

namespace shadecheck::compare {
namespace {

using namespace shadecheck::report;  // the writers of the results under test

using image::Frame;

void set(Frame& frame, std::string_view channel, int x, int y, float value) {
    frame.channel(channel)[static_cast<std::size_t>(y) * frame.width() + x] = value;
}

void setSpecular(Frame& frame, int x, int y, float value) {
    for (std::string_view c : image::aov::specular) set(frame, c, x, y, value);
}

// 40x40, one object (id 2) covering everything, four primitives by quadrant:
// 0 top left, 1 top right (x >= 20), 2 bottom left (y >= 20), 3 bottom right.
Frame quadrants() {
    Frame f = image::aov::makeRenderFrame(40, 40);
    for (int y = 0; y < 40; ++y) {
        for (int x = 0; x < 40; ++x) {
            set(f, "A", x, y, 1.0f);
            set(f, "objectID", x, y, 2.0f);
            set(f, "primID", x, y, static_cast<float>((x >= 20) + 2 * (y >= 20)));
            for (std::string_view c : image::aov::color) set(f, c, x, y, 0.3f);
        }
    }
    return f;
}

// The 37 pixels with (x - cx)^2 + (y - cy)^2 <= 10: a disc of radius ~3.2.
template <typename Fn>
void disc(int cx, int cy, Fn fn) {
    for (int dy = -3; dy <= 3; ++dy) {
        for (int dx = -3; dx <= 3; ++dx) {
            if (dx * dx + dy * dy <= 10) fn(cx + dx, cy + dy);
        }
    }
}

TEST(CompareDetectors, AMissedHighlightOf37PixelsAtAKnownPlace) {
    Frame ref = quadrants();
    Frame test = quadrants();
    int discPixels = 0;
    // Centred on the boundary between primitives 0 and 1 (x = 20), at y = 10.
    disc(20, 10, [&](int x, int y) {
        setSpecular(ref, x, y, 0.5f);
        setSpecular(test, x, y, 0.125f);  // a quarter of the reference's: missed
        ++discPixels;
    });
    ASSERT_EQ(discPixels, 37);
    // A faint reference highlight below the 0.05 significance threshold: not reported.
    for (int x = 5; x < 12; ++x) setSpecular(ref, x, 30, 0.04f);

    Result r = compare(ref, test);
    ASSERT_TRUE(r.artifacts);
    const DetectorResult& missed = r.artifacts->missedHighlight;
    ASSERT_EQ(missed.count(), 1u);
    const Region& region = missed.regions[0];
    EXPECT_EQ(region.pixels, 37u);
    EXPECT_EQ(region.minX, 17);
    EXPECT_EQ(region.maxX, 23);
    EXPECT_EQ(region.minY, 7);
    EXPECT_EQ(region.maxY, 13);
    EXPECT_NEAR(region.peakReferenceSpecular, 0.5, 1e-12);
    EXPECT_NEAR(region.peakTestSpecular, 0.125, 1e-12);
    EXPECT_NEAR(region.energyLost, 37 * 0.375, 1e-9);
    EXPECT_EQ(region.energyAdded, 0.0);
    EXPECT_EQ(region.primitives, (std::vector<PrimitiveId>{{2, 0}, {2, 1}}));
    EXPECT_EQ(r.artifacts->smearedHighlight.count(), 0u);
    EXPECT_EQ(r.artifacts->faceting.count(), 0u);

    EXPECT_EQ(metricValue(r, "missed_highlight.count"), 1.0);
    EXPECT_EQ(metricValue(r, "missed_highlight.pixels"), 37.0);
    EXPECT_NEAR(*metricValue(r, "missed_highlight.energy_lost"), 37 * 0.375, 1e-9);
    EXPECT_EQ(metricValue(r, "missed_highlight.energy_added"), 0.0);
    EXPECT_EQ(metricValue(r, "smeared_highlight.count"), 0.0);

    std::string text = formatText(r, "ref", "test");
    EXPECT_NE(text.find("missed_highlight: 1 region, 37 pixels, specular energy lost 13.875"),
              std::string::npos)
        << text;
    EXPECT_NE(text.find("(17, 7)-(23, 13): 37 pixels"), std::string::npos) << text;
    EXPECT_NE(text.find("primitives 2:0 2:1"), std::string::npos) << text;

    nlohmann::json j = toJson(r)["detectors"]["missed_highlight"];
    EXPECT_EQ(j["count"], 1);
    EXPECT_EQ(j["regions"][0]["box"]["min_x"], 17);
    EXPECT_EQ(j["regions"][0]["pixels"], 37);
    EXPECT_EQ(j["regions"][0]["primitives"], nlohmann::json::parse("[[2, 0], [2, 1]]"));
}

TEST(CompareDetectors, HalfOfTheReferenceIsNotMissed) {
    Frame ref = quadrants();
    Frame test = quadrants();
    disc(10, 10, [&](int x, int y) {
        setSpecular(ref, x, y, 0.5f);
        setSpecular(test, x, y, 0.25f);  // exactly half: the rule is "less than half"
    });
    Result r = compare(ref, test);
    EXPECT_EQ(r.artifacts->missedHighlight.count(), 0u);

    CompareOptions o;
    o.detectors.highlightRatio = 0.6;  // now 0.25 < 0.6 * 0.5
    EXPECT_EQ(compare(ref, test, o).artifacts->missedHighlight.pixels, 37u);
    o.detectors.highlightRatio = 0.5;
    o.detectors.highlightThreshold = 0.6;  // the reference's 0.5 is no longer significant
    disc(10, 10, [&](int x, int y) { setSpecular(test, x, y, 0.0f); });
    EXPECT_EQ(compare(ref, test, o).artifacts->missedHighlight.count(), 0u);
}

TEST(CompareDetectors, SmallRegionsAreIgnoredAndCounted) {
    Frame ref = quadrants();
    Frame test = quadrants();
    for (int x = 5; x < 8; ++x) setSpecular(ref, x, 5, 0.5f);  // 3 pixels
    setSpecular(ref, 30, 30, 0.5f);                          // 1 pixel
    Result r = compare(ref, test);
    const DetectorResult& missed = r.artifacts->missedHighlight;
    EXPECT_EQ(missed.count(), 0u);
    EXPECT_EQ(missed.ignoredRegions, 2u);
    EXPECT_EQ(missed.ignoredPixels, 4u);
    EXPECT_EQ(missed.pixels, 0u);

    CompareOptions o;
    o.detectors.minRegionPixels = 3;
    Result kept = compare(ref, test, o);
    ASSERT_EQ(kept.artifacts->missedHighlight.count(), 1u);
    EXPECT_EQ(kept.artifacts->missedHighlight.regions[0].pixels, 3u);
    EXPECT_EQ(kept.artifacts->missedHighlight.ignoredRegions, 1u);
}

TEST(CompareDetectors, ASmearedHighlightIsTheConverse) {
    Frame ref = quadrants();
    Frame test = quadrants();
    // A 5x4 block and a 2x2 block touching it only diagonally: one 8-connected region.
    for (int y = 24; y < 28; ++y) {
        for (int x = 24; x < 29; ++x) {
            setSpecular(test, x, y, 0.75f);
            setSpecular(ref, x, y, 0.25f);  // a third of the test's
        }
    }
    for (int y = 28; y < 30; ++y) {
        for (int x = 29; x < 31; ++x) setSpecular(test, x, y, 0.75f);
    }
    Result r = compare(ref, test);
    EXPECT_EQ(r.artifacts->missedHighlight.count(), 0u);
    const DetectorResult& smeared = r.artifacts->smearedHighlight;
    ASSERT_EQ(smeared.count(), 1u);
    const Region& region = smeared.regions[0];
    EXPECT_EQ(region.pixels, 24u);
    EXPECT_EQ(region.minX, 24);
    EXPECT_EQ(region.maxX, 30);
    EXPECT_EQ(region.minY, 24);
    EXPECT_EQ(region.maxY, 29);
    EXPECT_NEAR(region.energyAdded, 20 * 0.5 + 4 * 0.75, 1e-9);
    EXPECT_EQ(region.energyLost, 0.0);
    EXPECT_NEAR(region.peakTestSpecular, 0.75, 1e-12);
    EXPECT_NEAR(region.peakReferenceSpecular, 0.25, 1e-12);
    EXPECT_EQ(region.primitives, (std::vector<PrimitiveId>{{2, 3}}));
    EXPECT_NEAR(*metricValue(r, "smeared_highlight.energy_added"), 13.0, 1e-9);
}

TEST(CompareDetectors, HighlightsOnCoverageDifferencesAreNotArtifacts) {
    Frame ref = quadrants();
    Frame test = quadrants();
    for (int y = 5; y < 10; ++y) {
        for (int x = 5; x < 10; ++x) {
            setSpecular(ref, x, y, 0.5f);
            set(test, "A", x, y, 0.0f);  // the test does not cover these pixels
            set(test, "objectID", x, y, -1.0f);
            set(test, "primID", x, y, -1.0f);
        }
    }
    Result r = compare(ref, test);
    EXPECT_EQ(r.classes->coverage.size(), 25u);
    EXPECT_EQ(r.artifacts->missedHighlight.count(), 0u);
}

// 30x10: the test is flat shaded over three vertical triangles (x < 10, 10..19, 20..29)
// with colors 0.2, 0.4, 0.6; `reference` says what the reference looks like.
struct FacetPair {
    Frame reference = image::aov::makeRenderFrame(30, 10);
    Frame test = image::aov::makeRenderFrame(30, 10);

    template <typename RefColor>
    explicit FacetPair(RefColor refColor) {
        for (int y = 0; y < 10; ++y) {
            for (int x = 0; x < 30; ++x) {
                for (Frame* f : {&reference, &test}) {
                    set(*f, "A", x, y, 1.0f);
                    set(*f, "objectID", x, y, 0.0f);
                }
                set(reference, "primID", x, y, 0.0f);  // an exact surface: one "primitive"
                set(test, "primID", x, y, static_cast<float>(x / 10));
                for (std::string_view c : image::aov::color) {
                    set(test, c, x, y, 0.2f + 0.2f * static_cast<float>(x / 10));
                    set(reference, c, x, y, refColor(x));
                }
            }
        }
    }
};

TEST(CompareDetectors, FacetingAtTheTestsPrimitiveBoundaries) {
    // The reference is a smooth ramp from 0.2 to 0.6: steps of 0.0138 per pixel.
    FacetPair pair([](int x) { return 0.2f + 0.4f * static_cast<float>(x) / 29.0f; });
    Result r = compare(pair.reference, pair.test);
    ASSERT_TRUE(r.artifacts);
    const DetectorResult& faceting = r.artifacts->faceting;
    // Both steps (x = 9 | 10 and 19 | 20) are on object 0: one faceted surface, not two.
    ASSERT_EQ(faceting.count(), 1u);
    EXPECT_EQ(faceting.regions[0].minX, 9);
    EXPECT_EQ(faceting.regions[0].maxX, 20);
    EXPECT_EQ(faceting.regions[0].minY, 0);
    EXPECT_EQ(faceting.regions[0].maxY, 9);
    EXPECT_EQ(faceting.regions[0].pixels, 40u);
    EXPECT_EQ(faceting.pixels, 40u);
    EXPECT_EQ(faceting.regions[0].primitives, (std::vector<PrimitiveId>{{0, 0}, {0, 1}, {0, 2}}));
    EXPECT_EQ(metricValue(r, "faceting.count"), 1.0);
    EXPECT_EQ(metricValue(r, "faceting.pixels"), 40.0);
    EXPECT_EQ(metricValue(r, "faceting.energy_lost"), 0.0);  // no specular in this pair
}

TEST(CompareDetectors, StepsTheReferenceHasTooAreNotFaceting) {
    FacetPair same([](int x) { return 0.2f + 0.2f * static_cast<float>(x / 10); });
    EXPECT_EQ(compare(same.reference, same.test).artifacts->faceting.count(), 0u);

    // A step just over the threshold is faceting, one just under is not.
    FacetPair almost([](int x) { return 0.2f + 0.2f * static_cast<float>(x / 10); });
    CompareOptions o;
    o.detectors.facetStep = 0.2001;  // the test's steps are 0.2, the reference has none...
    for (int y = 0; y < 10; ++y) {
        for (int x = 0; x < 30; ++x) {
            for (std::string_view c : image::aov::color) set(almost.reference, c, x, y, 0.4f);
        }
    }
    EXPECT_EQ(compare(almost.reference, almost.test, o).artifacts->faceting.count(), 0u);
    o.detectors.facetStep = 0.1999;
    EXPECT_EQ(compare(almost.reference, almost.test, o).artifacts->faceting.pixels, 40u);
}

// Two objects, each flat shaded over two triangles: a faceted surface each, numbered in
// scan order of their first flagged pixel.
TEST(CompareDetectors, FacetingIsOneRegionPerObject) {
    FacetPair pair([](int x) { return 0.2f + 0.4f * static_cast<float>(x) / 29.0f; });
    for (int y = 0; y < 10; ++y) {
        for (int x = 0; x < 30; ++x) {
            for (Frame* f : {&pair.reference, &pair.test}) set(*f, "objectID", x, y, y < 5 ? 3.0f : 1.0f);
        }
    }
    const Result r = compare(pair.reference, pair.test);
    const DetectorResult& faceting = r.artifacts->faceting;
    ASSERT_EQ(faceting.count(), 2u);
    EXPECT_EQ(faceting.regions[0].minY, 0);
    EXPECT_EQ(faceting.regions[0].maxY, 4);
    EXPECT_EQ(faceting.regions[0].primitives.front().object, 3);
    EXPECT_EQ(faceting.regions[1].minY, 5);
    EXPECT_EQ(faceting.regions[1].maxY, 9);
    EXPECT_EQ(faceting.regions[1].primitives.front().object, 1);
    for (const Region& region : faceting.regions) {
        EXPECT_EQ(region.minX, 9);
        EXPECT_EQ(region.maxX, 20);
    }
}

// Gouraud over a coarse mesh near a silhouette: the color runs steeply (0.05 a pixel)
// but continuously across the test's primitive boundaries, where the reference is
// flat. That is a slope, not a facet; a jump of 0.1 on top of the same ramp is one.
TEST(CompareDetectors, ASteepContinuousRampIsNotFaceting) {
    for (float jump : {0.0f, 0.1f}) {
        SCOPED_TRACE("jump " + std::to_string(jump));
        FacetPair pair([](int) { return 0.5f; });
        for (int y = 0; y < 10; ++y) {
            for (int x = 0; x < 30; ++x) {
                const float ramp = 0.05f * static_cast<float>(x) + (x >= 20 ? jump : 0.0f);
                for (std::string_view c : image::aov::color) set(pair.test, c, x, y, ramp);
            }
        }
        const Result r = compare(pair.reference, pair.test);
        const DetectorResult& faceting = r.artifacts->faceting;
        if (jump == 0.0f) {
            EXPECT_EQ(faceting.count(), 0u);
        } else {
            ASSERT_EQ(faceting.count(), 1u);  // the jump at x = 19 | 20, not the edge at 9 | 10
            EXPECT_EQ(faceting.regions[0].minX, 19);
            EXPECT_EQ(faceting.regions[0].maxX, 20);
        }
    }
}

// Next to a silhouette the test's color can rise steeply and ever less steeply, from
// the background inwards: Phong over a coarse squashed sphere (the stress catalog's
// non-uniform-scale scene) went 0.13, 0.32, 0.44, 0.49 down a column, across a
// primitive boundary between the first two, where the exact reference changed by 0.04.
// The step across (0.19) beats the step after it (0.13) by more than facetStep, but the
// step before it is off the surface: a continuous ramp, not judged. The same steps with
// the surface on both sides of the boundary are judged (and here flagged) as before.
TEST(CompareDetectors, ARampAtTheSilhouetteIsNotJudged) {
    struct Case {
        const char* name;
        float column[8];  // rows 0..7; row 0 is background
        int boundary;     // the first row of the second primitive
        std::size_t regions;
    };
    const Case cases[] = {
        {"at the silhouette", {0.0f, 0.1324f, 0.3184f, 0.4442f, 0.4860f, 0.5100f, 0.5250f, 0.5350f}, 2, 0u},
        {"a pixel inside", {0.0f, 0.0500f, 0.1324f, 0.3184f, 0.4442f, 0.4860f, 0.5100f, 0.5250f}, 3, 1u},
    };
    for (const Case& c : cases) {
        SCOPED_TRACE(c.name);
        FacetPair pair([](int) { return 0.0f; });
        for (int y = 0; y < 10; ++y) {
            const bool background = y == 0;
            const float value = y < 8 ? c.column[y] : c.column[7];
            for (int x = 0; x < 30; ++x) {
                for (Frame* f : {&pair.reference, &pair.test}) {
                    set(*f, "A", x, y, background ? 0.0f : 1.0f);
                    set(*f, "objectID", x, y, background ? -1.0f : 0.0f);
                    set(*f, "primID", x, y, background ? -1.0f : 0.0f);
                }
                if (!background && y >= c.boundary) set(pair.test, "primID", x, y, 1.0f);
                for (std::string_view channel : image::aov::color) {
                    set(pair.test, channel, x, y, value);
                    set(pair.reference, channel, x, y, background ? 0.0f : 0.45f + 0.01f * static_cast<float>(y));
                }
            }
        }
        EXPECT_EQ(compare(pair.reference, pair.test).artifacts->faceting.count(), c.regions);
    }
}

TEST(CompareDetectors, NoSpecularLayerMeansNoDetectors) {
    Frame plain(8, 8);
    for (const char* c : {"R", "G", "B", "A", "objectID", "primID"}) plain.addChannel(c, 0.0f);
    Result r = compare(plain, plain);
    EXPECT_TRUE(r.classes);
    EXPECT_FALSE(r.artifacts);
    EXPECT_FALSE(metricValue(r, "missed_highlight.count"));
    EXPECT_FALSE(metricValue(r, "faceting.pixels"));
    EXPECT_TRUE(toJson(r)["detectors"].is_null());
}

TEST(CompareDetectors, PeakSpecularLuminanceIsTheBrightestCoveredPixel) {
    Frame f = quadrants();
    EXPECT_EQ(peakSpecularLuminance(f), 0.0);
    set(f, "specular.G", 5, 5, 0.5f);   // Y = 0.7152 * 0.5
    set(f, "specular.R", 30, 30, 0.6f);  // Y = 0.2126 * 0.6: less
    EXPECT_DOUBLE_EQ(peakSpecularLuminance(f), 0.7152 * 0.5);
    setSpecular(f, 7, 7, 2.0f);
    set(f, "A", 7, 7, 0.0f);  // brighter, but not on a surface
    EXPECT_DOUBLE_EQ(peakSpecularLuminance(f), 0.7152 * 0.5);
}

TEST(CompareDetectors, BadOptionsAreRejected) {
    Frame f = quadrants();
    auto rejects = [&f](DetectorOptions d) {
        CompareOptions o;
        o.detectors = d;
        try {
            compare(f, f, o);
        } catch (const std::invalid_argument&) {
            return true;
        }
        return false;
    };
    DetectorOptions d;
    EXPECT_FALSE(rejects(d));
    d.highlightThreshold = 0;
    EXPECT_TRUE(rejects(d));
    d = {};
    d.highlightRatio = 1.0;
    EXPECT_TRUE(rejects(d));
    d = {};
    d.facetStep = std::nan("");
    EXPECT_TRUE(rejects(d));
    d = {};
    d.minRegionPixels = 0;
    EXPECT_TRUE(rejects(d));
}

TEST(CompareComponents, EightConnectedAndNumberedInScanOrder) {
    // . X . . X
    // X . . . X
    // . . X . .
    const std::vector<std::uint8_t> mask = {0, 1, 0, 0, 1,  //
                                            1, 0, 0, 0, 1,  //
                                            0, 0, 1, 0, 0};
    Components c = connectedComponents(mask, 5, 3);
    EXPECT_EQ(c.count, 3);
    EXPECT_EQ(std::vector<int>(c.labels.begin(), c.labels.end()), (std::vector<int>{-1, 0, -1, -1, 1,  //
                                          0, -1, -1, -1, 1,  //
                                          -1, -1, 2, -1, -1}));
    EXPECT_THROW(connectedComponents(mask, 4, 3), std::invalid_argument);
}

// Two Regions, every field, energies bit for bit.
void expectSameRegions(const DetectorResult& a, const DetectorResult& b) {
    ASSERT_EQ(a.regions.size(), b.regions.size());
    for (std::size_t k = 0; k < a.regions.size(); ++k) {
        const Region& x = a.regions[k];
        const Region& y = b.regions[k];
        EXPECT_EQ(std::tie(x.minX, x.minY, x.maxX, x.maxY, x.pixels), std::tie(y.minX, y.minY, y.maxX, y.maxY, y.pixels)) << k;
        EXPECT_EQ(std::bit_cast<std::uint64_t>(x.energyLost), std::bit_cast<std::uint64_t>(y.energyLost)) << x;
        EXPECT_EQ(std::bit_cast<std::uint64_t>(x.energyAdded), std::bit_cast<std::uint64_t>(y.energyAdded)) << x;
        EXPECT_EQ(x.peakReferenceSpecular, y.peakReferenceSpecular) << x;
        EXPECT_EQ(x.peakTestSpecular, y.peakTestSpecular) << x;
        EXPECT_EQ(x.primitives, y.primitives) << x;
    }
    EXPECT_EQ(a.pixels, b.pixels);
    EXPECT_EQ(std::bit_cast<std::uint64_t>(a.energyLost), std::bit_cast<std::uint64_t>(b.energyLost));
    EXPECT_EQ(std::bit_cast<std::uint64_t>(a.energyAdded), std::bit_cast<std::uint64_t>(b.energyAdded));
    EXPECT_EQ(a.ignoredRegions, b.ignoredRegions);
    EXPECT_EQ(a.ignoredPixels, b.ignoredPixels);
}

// The highlight detectors keep whole components and report them without labelling the
// kept ones again: that must be what the plain way, labelling their union, reports.
TEST(CompareRegions, KeptComponentsAreTheRegionsOfTheirUnion) {
    Frame reference = quadrants();
    Frame test = quadrants();
    std::uint32_t state = 5;
    auto next = [&state] {
        state = state * 1664525u + 1013904223u;
        return state >> 8;
    };
    std::vector<std::uint8_t> mask(reference.pixelCount(), 0);
    for (std::size_t i = 0; i < mask.size(); ++i) {
        mask[i] = next() % 3 == 0;
        for (std::string_view c : image::aov::specular) {
            reference.channel(c)[i] = static_cast<float>(next() % 1000) / 999.0f;
            test.channel(c)[i] = static_cast<float>(next() % 1000) / 999.0f;
        }
        if (next() % 11 == 0) reference.channel("A")[i] = 0.0f;  // background: no primitive
    }
    const PixelClasses classes = classifyPixels(reference, test, SurfaceMatch::sameMesh);
    const DetectorInput input = makeDetectorInput(reference, test, classes);
    const Components components = connectedComponents(mask, 40, 40);
    ASSERT_GT(components.count, 20);
    std::vector<std::uint8_t> kept(static_cast<std::size_t>(components.count));
    for (std::uint8_t& k : kept) k = next() % 2;
    std::vector<std::uint8_t> keptMask(mask.size(), 0);
    for (std::size_t i = 0; i < mask.size(); ++i) {
        keptMask[i] = components.labels[i] >= 0 && kept[static_cast<std::size_t>(components.labels[i])];
    }
    DetectorOptions options;
    options.minRegionPixels = 3;
    expectSameRegions(regionsOf(components, kept, input, options, input.referenceSpecular, input.testSpecular),
                      regionsOf(keptMask, input, options));
    EXPECT_THROW(regionsOf(components, std::vector<std::uint8_t>(1), input, options, input.referenceSpecular,
                           input.testSpecular),
                 std::invalid_argument);
}

// The luminance the detectors read is computed where it is read: the same doubles as
// specularLuminance of the planes, NaN and infinities included.
TEST(CompareRegions, LuminanceIsSpecularLuminanceOfThePlanes) {
    Frame f = quadrants();
    const float values[] = {0.0f, -0.0f, 0.25f, 1e30f, -3.0f, std::numeric_limits<float>::quiet_NaN(),
                            std::numeric_limits<float>::infinity(), std::numeric_limits<float>::denorm_min()};
    for (std::size_t i = 0; i < f.pixelCount(); ++i) {
        set(f, "specular.R", static_cast<int>(i % 40), static_cast<int>(i / 40), values[i % 8]);
        set(f, "specular.G", static_cast<int>(i % 40), static_cast<int>(i / 40), values[(i / 8) % 8]);
        set(f, "specular.B", static_cast<int>(i % 40), static_cast<int>(i / 40), values[(i / 64) % 8]);
    }
    const Luminance y(f, image::aov::specular);
    ASSERT_EQ(y.size(), f.pixelCount());
    for (std::size_t i = 0; i < f.pixelCount(); ++i) {
        const double plain =
            specularLuminance(f.channel("specular.R")[i], f.channel("specular.G")[i], f.channel("specular.B")[i]);
        EXPECT_EQ(std::bit_cast<std::uint64_t>(y[i]), std::bit_cast<std::uint64_t>(plain)) << i;
    }
    EXPECT_TRUE(Luminance(image::Frame(2, 2), image::aov::specular).empty());
}

void setDiffuse(Frame& frame, int x, int y, float value) {
    for (std::string_view c : image::aov::diffuse) set(frame, c, x, y, value);
}

// A light pool: diffuse 0.6 at (cx, cy) falling off as 1 / (1 + d^2 / 9) over the frame,
// as a point light just above a floor lights it.
void pool(Frame& frame, int cx, int cy) {
    for (int y = 0; y < frame.height(); ++y) {
        for (int x = 0; x < frame.width(); ++x) {
            const float d2 = static_cast<float>((x - cx) * (x - cx) + (y - cy) * (y - cy));
            setDiffuse(frame, x, y, 0.6f / (1.0f + d2 / 9.0f));
        }
    }
}

TEST(LightPools, APoolTheTestDoesNotShowIsMissedWithItsEnergy) {
    Frame ref = quadrants();
    Frame test = quadrants();
    pool(ref, 10, 10);  // inside primitive 0, away from every vertex
    for (int y = 0; y < 40; ++y) {
        for (int x = 0; x < 40; ++x) setDiffuse(test, x, y, 0.01f);  // Gouraud: the corners' darkness
    }
    Result r = compare(ref, test);
    ASSERT_TRUE(r.artifacts);
    ASSERT_EQ(r.artifacts->missedLightPool.count(), 1u) << r;
    const Region& found = r.artifacts->missedLightPool.regions[0];
    EXPECT_LE(found.minX, 10);
    EXPECT_GE(found.maxX, 10);
    EXPECT_NEAR(found.peakReferenceSpecular, 0.6, 1e-6);  // the diffuse peak, despite the name
    EXPECT_GT(found.energyLost, 0.0);
    EXPECT_EQ(r.artifacts->smearedLightPool.count(), 0u);
    EXPECT_EQ(metricValue(r, "missed_light_pool.count"), 1.0);
    // The test shows the pool (as Phong does): nothing is missed.
    Result shown = compare(ref, ref);
    EXPECT_EQ(shown.artifacts->missedLightPool.count(), 0u);
    // The converse is a smeared pool.
    Result smeared = compare(test, ref);
    EXPECT_EQ(smeared.artifacts->smearedLightPool.count(), 1u);
    EXPECT_EQ(smeared.artifacts->missedLightPool.count(), 0u);
}

TEST(LightPools, ARampTheTestShadesLowerIsNoPool) {
    // A coarse sphere's side under a directional light: the test is darker over a band
    // whose brightness keeps rising beyond it (the reference's maximum is not inside).
    Frame ref = quadrants();
    Frame test = quadrants();
    for (int y = 0; y < 40; ++y) {
        for (int x = 0; x < 40; ++x) {
            const float ramp = 0.02f * static_cast<float>(x);  // 0 .. 0.78, brightest at the right
            setDiffuse(ref, x, y, ramp);
            setDiffuse(test, x, y, x < 20 ? 0.0f : ramp);  // the left half shaded far lower
        }
    }
    Result r = compare(ref, test);
    ASSERT_TRUE(r.artifacts);
    EXPECT_EQ(r.artifacts->missedLightPool.count(), 0u) << r;
}

TEST(EffectRegions, TheEffectsComparisonNamesShadowsAndReflectionsNotArtifacts) {
    Frame with = quadrants();
    Frame without = quadrants();
    disc(10, 10, [&](int x, int y) {
        for (std::string_view c : image::aov::color) set(with, c, x, y, 0.05f);  // a shadow: darker with effects
    });
    disc(30, 30, [&](int x, int y) {
        for (std::string_view c : image::aov::color) set(with, c, x, y, 0.6f);  // a mirror image: brighter
        setSpecular(with, x, y, 0.0f);
    });
    CompareOptions options;
    options.detect = DetectorSet::effects;
    Result r = compare(with, without, options);
    EXPECT_FALSE(r.artifacts);
    ASSERT_TRUE(r.effectChanges);
    EXPECT_EQ(r.effectChanges->shadow.count(), 1u);
    EXPECT_EQ(r.effectChanges->shadow.pixels, 37u);
    EXPECT_EQ(r.effectChanges->reflection.count(), 1u);
    EXPECT_EQ(metricValue(r, "shadow.count"), 1.0);
    EXPECT_FALSE(metricValue(r, "missed_highlight.count"));  // not looked for
    // The same frames compared as shading: no effect regions, artifacts instead.
    Result shading = compare(with, without);
    EXPECT_TRUE(shading.artifacts);
    EXPECT_FALSE(shading.effectChanges);
    EXPECT_FALSE(metricValue(shading, "shadow.count"));
}

}  // namespace
}  // namespace shadecheck::compare
