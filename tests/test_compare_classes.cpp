// Tests of error by cause: interior, seam, edge, coverage and background pixels, per-class and
// per-shading-term statistics, on synthetic render frames whose classes are known.
#include <cstdint>
#include <limits>
#include <utility>
#include <vector>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "compare/compare.h"
#include "compare/metrics.h"
#include "compare/pixel_classes.h"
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

// Covers the rectangle [x0, x1) x [y0, y1) with primitive `primitive` of `object`, color
// 0.5 grey.
void cover(Frame& frame, int x0, int y0, int x1, int y1, int object, int primitive) {
    for (int y = y0; y < y1; ++y) {
        for (int x = x0; x < x1; ++x) {
            set(frame, "A", x, y, 1.0f);
            set(frame, "objectID", x, y, static_cast<float>(object));
            set(frame, "primID", x, y, static_cast<float>(primitive));
            for (std::string_view c : image::aov::color) set(frame, c, x, y, 0.5f);
        }
    }
}

PixelClass classAt(const PixelClasses& classes, const Frame& frame, int x, int y) {
    return classes[static_cast<std::size_t>(y) * frame.width() + x];
}

std::size_t countOf(const PixelClasses& classes, PixelClass c) {
    return static_cast<std::size_t>(std::count(classes.begin(), classes.end(), c));
}

// 20x10, one object covering everything, primitive 0 left of x = split and 1 from there.
Frame twoTriangles(int split = 10) {
    Frame f = image::aov::makeRenderFrame(20, 10);
    cover(f, 0, 0, split, 10, 0, 0);
    cover(f, split, 0, 20, 10, 0, 1);
    return f;
}

// Frames of one mesh (raster M against trace M): the class is what both engines hit at
// the pixel centre, whatever the neighbours show.
TEST(SameMeshClasses, TheSameTriangleIsInteriorRightUpToItsEdge) {
    PixelClasses classes = classifyPixels(twoTriangles(), twoTriangles(), SurfaceMatch::sameMesh);
    EXPECT_EQ(countOf(classes, PixelClass::interior), 200u);  // the boundary at x = 10 too
}

TEST(SameMeshClasses, AnotherTriangleOfTheObjectIsASeam) {
    // The engines give column 10 to different sides of the edge.
    PixelClasses classes = classifyPixels(twoTriangles(10), twoTriangles(11), SurfaceMatch::sameMesh);
    for (int y = 0; y < 10; ++y) {
        for (int x = 0; x < 20; ++x) {
            EXPECT_EQ(classAt(classes, twoTriangles(), x, y), x == 10 ? PixelClass::seam : PixelClass::interior)
                << x << ", " << y;
        }
    }
    Frame ref = image::aov::makeRenderFrame(11, 11);
    cover(ref, 0, 0, 11, 11, 0, 0);
    Frame test = ref;
    cover(test, 5, 5, 6, 6, 0, 1);  // one pixel of another primitive: its neighbours stay interior
    classes = classifyPixels(ref, test, SurfaceMatch::sameMesh);
    EXPECT_EQ(countOf(classes, PixelClass::seam), 1u);
    EXPECT_EQ(classAt(classes, ref, 4, 4), PixelClass::interior);
}

TEST(SameMeshClasses, CoverageAndObjectsAsBefore) {
    Frame ref = image::aov::makeRenderFrame(20, 10);
    Frame test = image::aov::makeRenderFrame(20, 10);
    cover(ref, 4, 2, 14, 8, 0, 0);   // 10 x 6
    cover(test, 4, 2, 16, 8, 0, 0);  // 12 x 6: columns 14 and 15 are covered by the test only
    cover(test, 4, 2, 6, 8, 2, 0);   // and columns 4, 5 by another object there
    PixelClasses classes = classifyPixels(ref, test, SurfaceMatch::sameMesh);
    EXPECT_EQ(countOf(classes, PixelClass::coverage), 24u);
    EXPECT_EQ(classAt(classes, ref, 14, 4), PixelClass::coverage);
    EXPECT_EQ(classAt(classes, ref, 5, 4), PixelClass::coverage);
    EXPECT_EQ(countOf(classes, PixelClass::interior), 48u);  // columns 6..13, rim included
    EXPECT_EQ(countOf(classes, PixelClass::background), 128u);
    EXPECT_EQ(countOf(classes, PixelClass::edge), 0u);
}

// A mesh against the true surface (raster M against trace exact): primitive ids name
// unrelated things, so only objects, coverage and depth make edges.
TEST(TrueSurfaceClasses, TheMeshInnerEdgesAreNotEdges) {
    Frame exact = twoTriangles();
    cover(exact, 0, 0, 20, 10, 0, 0);  // one analytic primitive
    PixelClasses classes = classifyPixels(exact, twoTriangles(), SurfaceMatch::trueSurface);
    EXPECT_EQ(countOf(classes, PixelClass::interior), 200u);
    EXPECT_EQ(countOf(classes, PixelClass::seam), 0u);
}

TEST(TrueSurfaceClasses, CoverageAndObjectBoundariesOfEitherFrameAreEdges) {
    Frame ref = image::aov::makeRenderFrame(20, 10);
    Frame test = image::aov::makeRenderFrame(20, 10);
    cover(ref, 4, 2, 14, 8, 0, 0);
    cover(test, 4, 2, 16, 8, 0, 0);
    PixelClasses classes = classifyPixels(ref, test, SurfaceMatch::trueSurface);
    EXPECT_EQ(countOf(classes, PixelClass::coverage), 12u);
    EXPECT_EQ(classAt(classes, ref, 13, 4), PixelClass::edge);  // the reference's rim
    EXPECT_EQ(classAt(classes, ref, 4, 4), PixelClass::edge);   // on both rims
    EXPECT_EQ(classAt(classes, ref, 3, 4), PixelClass::background);  // no surface, nothing to judge
    EXPECT_EQ(classAt(classes, ref, 8, 4), PixelClass::interior);
    EXPECT_EQ(countOf(classes, PixelClass::edge), 28u);      // the 10 x 6 rectangle's rim
    EXPECT_EQ(countOf(classes, PixelClass::interior), 32u);  // and what it encloses, 8 x 4
    Frame other = ref;
    cover(other, 9, 2, 14, 8, 3, 0);  // another object from x = 9
    classes = classifyPixels(ref, other, SurfaceMatch::trueSurface);
    EXPECT_EQ(classAt(classes, ref, 8, 4), PixelClass::edge);
    EXPECT_EQ(classAt(classes, ref, 7, 4), PixelClass::interior);
}

TEST(TrueSurfaceClasses, ADepthJumpIsAnEdgeASlopeIsNot) {
    Frame ref = image::aov::makeRenderFrame(20, 10);
    cover(ref, 0, 0, 20, 10, 0, 0);
    for (int y = 0; y < 10; ++y) {
        for (int x = 0; x < 20; ++x) {
            // A steep slope (2% a pixel) on the left, a spout 10% nearer from x = 12.
            set(ref, "Z", x, y, x < 12 ? 5.0f * (1.0f + 0.02f * static_cast<float>(x)) : 5.0f);
        }
    }
    PixelClasses classes = classifyPixels(ref, ref, SurfaceMatch::trueSurface);
    for (int x = 0; x < 20; ++x) {
        EXPECT_EQ(classAt(classes, ref, x, 5), x == 11 || x == 12 ? PixelClass::edge : PixelClass::interior) << x;
    }
    // Without Z, nothing tells a fold from a slope.
    Frame flat(20, 10);
    for (const char* c : {"A", "objectID", "primID"}) flat.addChannel(c, c[0] == 'A' ? 1.0f : 0.0f);
    EXPECT_EQ(countOf(classifyPixels(flat, flat, SurfaceMatch::trueSurface), PixelClass::interior), 200u);
}

TEST(SurfaceMatch, TheTrueSurfaceIsWhatOneFrameSaysItIs) {
    Frame mesh = twoTriangles();
    Frame exact = twoTriangles();
    exact.metadata()[std::string(image::aov::shadingKey)] = "exact";
    EXPECT_EQ(surfaceMatchOf(exact, mesh), SurfaceMatch::trueSurface);
    EXPECT_EQ(surfaceMatchOf(mesh, exact), SurfaceMatch::trueSurface);
    EXPECT_EQ(surfaceMatchOf(exact, exact), SurfaceMatch::sameMesh);  // effects: exact against exact
    EXPECT_EQ(surfaceMatchOf(mesh, mesh), SurfaceMatch::sameMesh);
    EXPECT_EQ(compare(exact, mesh).surfaces, SurfaceMatch::trueSurface);
}

TEST(CompareClasses, IdsUnderZeroCoverageAreBackground) {
    Frame ref = image::aov::makeRenderFrame(6, 6);
    Frame test = ref;
    set(test, "primID", 2, 2, 5.0f);  // garbage id where nothing is covered
    for (SurfaceMatch match : {SurfaceMatch::sameMesh, SurfaceMatch::trueSurface}) {
        EXPECT_EQ(countOf(classifyPixels(ref, test, match), PixelClass::background), 36u);
    }
}

TEST(CompareClasses, StatisticsPerClassSeparateTheCauses) {
    Frame ref = twoTriangles(10);
    Frame test = twoTriangles(11);            // column 10: a seam
    set(test, "G", 3, 3, 0.5f + 1.0f / 128);  // interior error 2^-7
    set(test, "R", 10, 5, 0.75f);             // seam error 0.25
    Result r = compare(ref, test);
    ASSERT_TRUE(r.classes);
    EXPECT_EQ(r.surfaces, SurfaceMatch::sameMesh);  // no metadata: the same mesh
    const ClassBreakdown& c = *r.classes;
    EXPECT_EQ(c.interior.size(), 190u);
    EXPECT_EQ(c.seam.size(), 10u);
    EXPECT_EQ(c.edge.size(), 0u);
    EXPECT_EQ(c.coverage.size(), 0u);
    EXPECT_EQ(c.background.size(), 0u);
    EXPECT_EQ(c.interior.max->error, 1.0 / 128);
    EXPECT_EQ(c.interior.max->x, 3);
    EXPECT_DOUBLE_EQ(*c.interior.mean, (1.0 / 128) / (190 * 3));
    EXPECT_EQ(c.seam.max->error, 0.25);
    EXPECT_EQ(c.seam.max->x, 10);
    EXPECT_EQ(c.seam.failPixels, 1u);
    EXPECT_DOUBLE_EQ(*c.seam.failPercent, 10.0);
    EXPECT_EQ(r.overall.max->error, 0.25);
    EXPECT_EQ(r.pixelClasses.size(), 200u);

    EXPECT_EQ(metricValue(r, "interior.max"), 1.0 / 128);
    EXPECT_EQ(metricValue(r, "interior.pixels"), 190.0);
    EXPECT_EQ(metricValue(r, "seam.max"), 0.25);
    EXPECT_EQ(metricValue(r, "seam.fail_percent"), 10.0);
    EXPECT_EQ(metricValue(r, "seam.p99"), 0.25);  // 10 pixels: the nearest rank is the max
}

TEST(CompareClasses, AnEmptyClassHasNoStatisticsButACount) {
    Result r = compare(twoTriangles(), twoTriangles());
    ASSERT_TRUE(r.classes);
    const ErrorStats& coverage = r.classes->coverage;
    EXPECT_EQ(coverage.size(), 0u);
    EXPECT_FALSE(coverage.mean);
    EXPECT_FALSE(coverage.max);
    EXPECT_FALSE(coverage.psnr);
    EXPECT_EQ(metricValue(r, "coverage.pixels"), 0.0);
    EXPECT_FALSE(metricValue(r, "coverage.max"));
    EXPECT_FALSE(metricValue(r, "coverage.fail_percent"));
    EXPECT_FALSE(metricValue(r, "coverage.psnr"));
    nlohmann::json j = toJson(r);
    EXPECT_TRUE(j["classes"]["coverage"]["mean"].is_null());
    EXPECT_EQ(j["classes"]["coverage"]["pixels"], 0);
}

TEST(CompareClasses, BackgroundDoesNotDiluteTheInterior) {
    // A 4x4 object in a 40x40 frame, one interior pixel off by 0.25.
    Frame ref = image::aov::makeRenderFrame(40, 40);
    cover(ref, 10, 10, 14, 14, 0, 0);
    Frame test = ref;
    set(test, "B", 11, 12, 0.75f);
    Result r = compare(ref, test);
    ASSERT_TRUE(r.classes);
    EXPECT_EQ(r.classes->interior.size(), 16u);  // one triangle in both: all of it
    EXPECT_DOUBLE_EQ(*r.classes->interior.mean, 0.25 / 48);
    EXPECT_EQ(*r.classes->interior.p99, 0.25);
    EXPECT_EQ(r.classes->background.size(), 40u * 40u - 16u);
    EXPECT_EQ(r.classes->background.max->error, 0.0);
}

TEST(CompareClasses, ShadingTermsOfTheInterior) {
    Frame ref = twoTriangles(10);
    Frame test = twoTriangles(11);
    set(test, "diffuse.G", 3, 3, 0.25f);   // interior: counts
    set(test, "diffuse.R", 10, 3, 0.5f);   // seam: not in the interior terms
    set(test, "specular.B", 15, 7, 0.125f);
    Result r = compare(ref, test);
    ASSERT_TRUE(r.classes);
    const auto& terms = r.classes->interiorTerms;
    ASSERT_EQ(terms.size(), 3u);
    EXPECT_EQ(terms.at("diffuse").max->error, 0.25);
    EXPECT_EQ(terms.at("diffuse").max->channel, "diffuse.G");
    EXPECT_EQ(terms.at("specular").max->error, 0.125);
    EXPECT_EQ(terms.at("ambient").max->error, 0.0);
    EXPECT_EQ(metricValue(r, "interior.diffuse.max"), 0.25);
    EXPECT_EQ(metricValue(r, "interior.specular.max"), 0.125);
    EXPECT_EQ(r.overall.max->error, 0.0);  // the color itself is the same in this pair

    // Without the layers the term metrics are undefined.
    Frame bare(4, 4);
    for (const char* c : {"R", "G", "B", "A", "objectID", "primID"}) bare.addChannel(c, 0.0f);
    Result noTerms = compare(bare, bare);
    ASSERT_TRUE(noTerms.classes);
    EXPECT_TRUE(noTerms.classes->interiorTerms.empty());
    EXPECT_FALSE(metricValue(noTerms, "interior.diffuse.max"));
    EXPECT_FALSE(noTerms.artifacts);  // no specular layer: no detectors
}

TEST(CompareClasses, NaNIsCountedInItsClass) {
    Frame ref = twoTriangles(10);
    Frame test = twoTriangles(11);
    set(test, "R", 10, 2, std::numeric_limits<float>::quiet_NaN());
    Result r = compare(ref, test);
    EXPECT_EQ(r.classes->seam.nonFinitePixels, 1u);
    EXPECT_EQ(r.classes->seam.pixels, 9u);
    EXPECT_EQ(metricValue(r, "seam.pixels"), 10.0);
    EXPECT_EQ(r.verdict, Verdict::fail);
}

TEST(CompareClasses, NoIdLayersMeansNoClasses) {
    Frame plain(4, 4);
    for (const char* c : {"R", "G", "B", "A"}) plain.addChannel(c, 0.5f);
    Result r = compare(plain, plain);
    EXPECT_FALSE(r.classes);
    EXPECT_TRUE(r.pixelClasses.empty());
    EXPECT_FALSE(metricValue(r, "interior.mean"));
    EXPECT_THROW(classifyPixels(plain, plain, SurfaceMatch::sameMesh), std::invalid_argument);

    CompareOptions statsOnly;
    statsOnly.explain = false;
    Result bare = compare(twoTriangles(), twoTriangles(), statsOnly);
    EXPECT_FALSE(bare.classes);
    EXPECT_FALSE(bare.artifacts);
}

TEST(CompareClasses, TheTextReportLeadsWithTheInterior) {
    Frame ref = twoTriangles(10);
    Frame test = twoTriangles(11);
    set(test, "G", 3, 3, 0.5f + 1.0f / 128);
    std::string text = formatText(compare(ref, test), "ref", "test");
    std::size_t interior = text.find("\n  Interior: 190 pixels, mean ");
    std::size_t edge = text.find("\n  Seam: 10 pixels");
    std::size_t coverage = text.find("\n  Coverage: 0 pixels, no statistics");
    std::size_t overall = text.find("\n  Mean error = ");
    ASSERT_NE(interior, std::string::npos) << text;
    ASSERT_NE(edge, std::string::npos) << text;
    ASSERT_NE(coverage, std::string::npos) << text;
    ASSERT_NE(overall, std::string::npos) << text;
    EXPECT_LT(interior, edge);
    EXPECT_LT(edge, overall);
    EXPECT_NE(text.find("max 0.0078125 @ (3, 3, G)"), std::string::npos) << text;
    EXPECT_NE(text.find("\n    diffuse: 190 pixels"), std::string::npos) << text;
}

// A frame of random ids over few objects and primitives, coverage with NaN and
// half-covered values, depth with jumps, NaN and infinities (or no Z at all): what the
// fast classifier must class exactly as the plain one does.
Frame randomIds(int width, int height, std::uint32_t seed, bool withDepth) {
    Frame f(width, height);
    for (std::string_view c : {image::aov::coverage, image::aov::objectId, image::aov::primitiveId}) f.addChannel(std::string(c));
    if (withDepth) f.addChannel(std::string(image::aov::depth));
    const float special[] = {std::numeric_limits<float>::quiet_NaN(), std::numeric_limits<float>::infinity(),
                             -std::numeric_limits<float>::infinity(), 0.0f, -0.0f, 0.5f};
    auto next = [&seed] { return seed = seed * 1664525u + 1013904223u, seed >> 8; };
    for (std::size_t i = 0; i < f.pixelCount(); ++i) {
        // Runs of the same surface, as renders have, with changes now and then.
        const bool change = next() % 5 == 0 || i == 0;
        f.channel("A")[i] = change ? special[next() % 6] + (next() % 2) : (i > 0 ? f.channel("A")[i - 1] : 1.0f);
        f.channel("objectID")[i] = change ? static_cast<float>(next() % 3) : f.channel("objectID")[i - 1];
        f.channel("primID")[i] = next() % 4 == 0 ? static_cast<float>(next() % 5) : (i > 0 ? f.channel("primID")[i - 1] : 0.0f);
        if (next() % 50 == 0) f.channel("primID")[i] = special[next() % 6];
        if (withDepth) {
            float z = 1.0f + static_cast<float>(next() % 100) * (next() % 3 == 0 ? 0.01f : 0.0001f);
            if (next() % 40 == 0) z = special[next() % 6];
            f.channel("Z")[i] = z;
        }
    }
    return f;
}

TEST(ClassifyPixels, TheFastPathClassesEveryPixelAsThePlainOneDoes) {
    const std::pair<int, int> sizes[] = {{1, 1}, {1, 7}, {7, 1}, {2, 2}, {17, 13}, {64, 3}, {33, 65}, {127, 31}};
    std::uint32_t seed = 11;
    for (const auto& [width, height] : sizes) {
        for (bool withDepth : {false, true}) {
            const Frame reference = randomIds(width, height, seed, withDepth);
            const Frame test = randomIds(width, height, seed + 1, withDepth && seed % 3 != 0);  // some without Z
            seed += 2;
            for (SurfaceMatch match : {SurfaceMatch::sameMesh, SurfaceMatch::trueSurface}) {
                const PixelClasses fast = classifyPixels(reference, test, match);
                const PixelClasses plain = classifyPixelsPlain(reference, test, match);
                EXPECT_EQ(fast, plain) << width << "x" << height << (withDepth ? " with Z" : "") << " match "
                                       << static_cast<int>(match);
                // Against itself too: the same frame is all interior, background and edges.
                EXPECT_EQ(classifyPixels(reference, reference, match), classifyPixelsPlain(reference, reference, match));
            }
        }
    }
}

}  // namespace
}  // namespace shadecheck::compare
