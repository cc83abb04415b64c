// image/provenance.h: the record's order and replacement rules, its place among a
// frame's metadata (and so in an EXR header), and the build's own facts.
#include <regex>
#include <string>

#include <gtest/gtest.h>

#include "image/exr_io.h"
#include "image/frame.h"
#include "image/provenance.h"
#include "support/run_command.h"
#include "support/temp_dir.h"

namespace {

using shadecheck::image::Provenance;

TEST(Provenance, KeepsTheOrderOfAssemblyAndReplacesInPlace) {
    Provenance record;
    record.set("b", "1");
    record.set("a", "2");
    record.set("b", "3");
    ASSERT_EQ(record.entries().size(), 2u);
    EXPECT_EQ(record.entries()[0], std::make_pair(std::string("b"), std::string("3")));
    EXPECT_EQ(record.entries()[1].first, "a");
    Provenance more;
    more.set("c", "4");
    more.set("a", "5");
    record.append(more);
    ASSERT_EQ(record.entries().size(), 3u);
    EXPECT_EQ(*record.find("a"), "5");
    EXPECT_EQ(record.entries()[2].first, "c");
    EXPECT_EQ(record.find("missing"), nullptr);
}

// writeExr stores metadata as string attributes: the record survives a round trip.
TEST(Provenance, TravelsInAnExrHeader) {
    Provenance record;
    record.set("scene.sha256", "0123");
    record.set("gl.renderer", "llvmpipe (LLVM 15.0.6, 256 bits)");
    shadecheck::image::Frame frame(2, 2);
    frame.addChannel("R", 0.5f);
    shadecheck::image::addToMetadata(record, frame.metadata());
    shadecheck::test_support::TempDir dir("provenance-exr");
    shadecheck::image::writeExr(frame, dir.file("f.exr"));
    const shadecheck::image::Frame back = shadecheck::image::readExr(dir.file("f.exr"));
    EXPECT_EQ(back.metadata().at("provenance:scene.sha256"), "0123");
    EXPECT_EQ(back.metadata().at("provenance:gl.renderer"), "llvmpipe (LLVM 15.0.6, 256 bits)");
}

TEST(Provenance, TheBuildsFactsAreThere) {
    const Provenance& build = shadecheck::image::buildProvenance();
    for (const char* key : {"shadecheck.version", "shadecheck.commit", "build.compiler", "build.type", "build.flags",
                            "build.fp_flags", "host.cpu", "host.cpu_features", "host.threads"}) {
        ASSERT_NE(build.find(key), nullptr) << key;
        EXPECT_FALSE(build.find(key)->empty()) << key;
    }
    // The pinned flags of CMakeLists.txt, found by the filter that picks the FP ones.
    EXPECT_NE(build.find("build.fp_flags")->find("-ffp-contract=off"), std::string::npos) << *build.find("build.fp_flags");
    EXPECT_EQ(build.find("build.fp_flags")->find("-Wall"), std::string::npos) << *build.find("build.fp_flags");
    EXPECT_TRUE(std::regex_match(*build.find("shadecheck.commit"), std::regex("[0-9a-f]{40}(-dirty)?|unknown")))
        << *build.find("shadecheck.commit");
    // The commit the source folder is at (when it is a checkout): the build's, not a guess.
    const auto head = shadecheck::test_support::runCommand("git -C '" SHADECHECK_SOURCE_DIR "' rev-parse HEAD");
    if (head.exitCode == 0) {
        EXPECT_EQ(build.find("shadecheck.commit")->substr(0, 40), head.out.substr(0, 40));
    }
}

}  // namespace
