// The tracer against images nobody on this project made: the CSE167 course's own ray
// tracer (scene1) and a student consensus render (scene4-ambient), from
// ../shared/conformance/cse167. Skipped, saying so, when that folder is absent.
//
// The scenes are rendered with the course's hw3 semantics, which the parser decides
// from the files (hw3 dialect: shadows on, reflection to maxdepth 5) and `exact`
// shading (the course intersects true spheres and ellipsoids). Nothing here is tuned
// to the images: the thresholds are the README's, with the reasons beside them.
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <string>

#include <gtest/gtest.h>

#include "image/aov.h"
#include "image/png_io.h"
#include "raytrace/tracer.h"
#include "scenes/parser.h"

namespace {

using namespace shadecheck;

// SHADECHECK_CONFORMANCE_DIR overrides the default, for a build tree whose source is
// not beside ../shared.
std::filesystem::path conformanceFolder() {
    if (const char* dir = std::getenv("SHADECHECK_CONFORMANCE_DIR")) return dir;
    return std::filesystem::path(SHADECHECK_SOURCE_DIR) / ".." / "shared" / "conformance" / "cse167";
}

// The course's 8-bit output: round(clamp(v, 0, 1) * 255).
int level(float v) {
    if (!(v > 0.0f)) return 0;
    if (v >= 1.0f) return 255;
    return static_cast<int>(std::lround(static_cast<double>(v) * 255.0));
}

// A pixel is "at an edge" when its objectID (background: -1) differs from a 4-neighbour's;
// the band is every pixel within `band` pixels (Chebyshev distance) of one. Defined from
// our own render, so it marks silhouettes and object boundaries, where a JPEG rings and
// where one pixel centre can fall on either side of an edge in two tracers.
std::vector<bool> edgeBand(const image::Frame& frame, int band) {
    const int w = frame.width(), h = frame.height();
    auto id = frame.channel(image::aov::objectId);
    std::vector<bool> edge(frame.pixelCount(), false);
    for (int y = 0; y < h; ++y) {
        for (int x = 0; x < w; ++x) {
            float here = id[static_cast<std::size_t>(y) * w + x];
            bool differs = (x + 1 < w && id[static_cast<std::size_t>(y) * w + x + 1] != here) ||
                           (y + 1 < h && id[static_cast<std::size_t>(y + 1) * w + x] != here);
            if (!differs) continue;
            for (int dy = -band; dy <= band + 1; ++dy) {
                for (int dx = -band; dx <= band + 1; ++dx) {
                    int bx = x + dx, by = y + dy;
                    if (bx >= 0 && by >= 0 && bx < w && by < h) edge[static_cast<std::size_t>(by) * w + bx] = true;
                }
            }
        }
    }
    return edge;
}

struct Agreement {
    std::size_t counted = 0;         // pixels compared (outside the band)
    std::size_t within = 0;          // of those, every channel within tolerance
    std::size_t coveredCounted = 0;  // the same, only where our render has a surface
    std::size_t coveredWithin = 0;
    int maxDifference = 0;           // levels, over the pixels compared

    double fraction() const { return counted ? static_cast<double>(within) / counted : 0.0; }
    double coveredFraction() const { return coveredCounted ? static_cast<double>(coveredWithin) / coveredCounted : 0.0; }
};

Agreement agreement(const image::Frame& ours, const image::Frame& reference, int tolerance, int band) {
    Agreement a;
    std::vector<bool> skip = band > 0 ? edgeBand(ours, band) : std::vector<bool>(ours.pixelCount(), false);
    auto coverage = ours.channel(image::aov::coverage);
    for (std::size_t p = 0; p < ours.pixelCount(); ++p) {
        if (skip[p]) continue;
        int worst = 0;
        for (std::string_view c : image::aov::color) {
            int mine = level(ours.channel(c)[p]);
            int theirs = static_cast<int>(std::lround(reference.channel(c)[p] * 255.0f));
            worst = std::max(worst, std::abs(mine - theirs));
        }
        bool ok = worst <= tolerance;
        ++a.counted;
        a.within += ok;
        if (coverage[p] > 0.0f) {
            ++a.coveredCounted;
            a.coveredWithin += ok;
        }
        a.maxDifference = std::max(a.maxDifference, worst);
    }
    return a;
}

class TracerConformance : public ::testing::Test {
protected:
    void SetUp() override {
        folder = conformanceFolder();
        if (!std::filesystem::is_directory(folder)) {
            GTEST_SKIP() << folder << " not found: the tracer is not checked against the course images";
        }
    }

    image::Frame render(const std::string& name) {
        scenes::Scene scene = scenes::parseSceneFile(folder / name);
        raytrace::TraceOptions options;
        options.shading = raytrace::TraceShading::exact;
        raytrace::TraceStats stats;
        image::Frame frame = raytrace::trace(scene, options, &stats);
        EXPECT_TRUE(stats.simulated.shadows) << name << ": hw3 semantics cast shadows";
        return frame;
    }

    void report(const std::string& what, const Agreement& a) {
        std::cout << what << ": " << 100.0 * a.fraction() << "% of " << a.counted << " pixels within tolerance ("
                  << 100.0 * a.coveredFraction() << "% of the " << a.coveredCounted << " covered), max difference "
                  << a.maxDifference << "/255\n";
        RecordProperty(what + ".percent", std::to_string(100.0 * a.fraction()));
        RecordProperty(what + ".covered_percent", std::to_string(100.0 * a.coveredFraction()));
    }

    std::filesystem::path folder;
};

// The course reference is a JPEG: ringing of a few levels near edges, hence 8/255 and
// the 2-pixel band; >99% leaves room for JPEG blocks in smooth gradients, not for a
// wrong camera, light or shadow (any of those moves thousands of pixels by far more).
TEST_F(TracerConformance, Scene1MatchesTheCourseReference) {
    image::Frame ours = render("scene1.test");
    image::Frame reference = image::readImage(folder / "scene1.course-reference.jpg");
    ASSERT_EQ(ours.width(), reference.width());
    ASSERT_EQ(ours.height(), reference.height());
    Agreement a = agreement(ours, reference, 8, 2);
    report("scene1", a);
    EXPECT_GT(a.fraction(), 0.99);
    // The quad covers a good part of the image, so agreement is not a black-on-black
    // match: on the quad itself, away from the edges by one JPEG block (an 8x8 block
    // straddling an edge rings across all of it, beyond the 2-pixel band), practically
    // every pixel agrees.
    Agreement inside = agreement(ours, reference, 8, 8);
    report("scene1.interior", inside);
    EXPECT_GT(inside.coveredCounted, ours.pixelCount() / 10);
    EXPECT_GT(inside.coveredFraction(), 0.999);
}

// Three independent student renders agree to within 1 level on all but 2 pixels, so
// 2/255 on >99.8% of all pixels, edges included (0.2% = 614 pixels: silhouette pixel
// centres that fall on either side of an edge in two tracers).
TEST_F(TracerConformance, Scene4AmbientMatchesTheStudentRender) {
    image::Frame ours = render("scene4-ambient.test");
    image::Frame reference = image::readImage(folder / "scene4-ambient.student-render.png");
    ASSERT_EQ(ours.width(), reference.width());
    ASSERT_EQ(ours.height(), reference.height());
    Agreement a = agreement(ours, reference, 2, 0);
    report("scene4-ambient", a);
    EXPECT_GT(a.fraction(), 0.998);
    EXPECT_GT(a.coveredCounted, ours.pixelCount() / 4);
    EXPECT_GT(a.coveredFraction(), 0.99);
}

}  // namespace
