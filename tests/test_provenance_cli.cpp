// End to end: every result the commands write carries the provenance record (README,
// "Provenance"), its scene hash checked against sha256sum of the file's bytes.
#include <cstdlib>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "image/exr_io.h"
#include "support/run_command.h"
#include "support/temp_dir.h"

namespace {

using nlohmann::json;
using shadecheck::test_support::CommandResult;
using shadecheck::test_support::readWholeFile;
using shadecheck::test_support::runCommand;
using shadecheck::test_support::TempDir;

const std::string binary = SHADECHECK_BINARY;
const std::string quad = SHADECHECK_SOURCE_DIR "/scenes/catalog/analytic/quad-directional.scene";

CommandResult shadecheck(const std::string& arguments) { return runCommand(binary + " " + arguments); }

std::string sha256sum(const std::string& path) {
    const CommandResult sum = runCommand("sha256sum '" + path + "'");
    EXPECT_EQ(sum.exitCode, 0) << sum.err;
    return sum.out.substr(0, 64);
}

// A copy of the quad scene in dir, so that the test may change it.
std::string sceneCopy(const TempDir& dir, const std::string& extra = "") {
    return dir.write("quad.scene", readWholeFile(quad) + extra);
}

void expectRunRecord(const json& record) {
    for (const char* key : {"shadecheck.version", "shadecheck.commit", "build.compiler", "build.fp_flags", "host.cpu",
                            "host.threads", "gl.renderer", "gl.version", "embree.version", "embree.isa",
                            "trace.threads"}) {
        ASSERT_TRUE(record.contains(key)) << key << " missing from " << record.dump();
        EXPECT_FALSE(record[key].get<std::string>().empty()) << key;
    }
}

TEST(ProvenanceCli, VerifysJsonJunitAndPageRecordTheRunAndEachCase) {
    TempDir dir("provenance-verify");
    const std::string scene = sceneCopy(dir);
    const CommandResult run = shadecheck("verify '" + scene + "' --modes flat,phong --size 32x32 --json '" +
                                         dir.file("v.json") + "' --junit '" + dir.file("v.xml") + "' --html '" +
                                         dir.file("page") + "'");
    ASSERT_EQ(run.exitCode, 0) << run.out << run.err;
    const std::string hash = sha256sum(scene);

    const json v = json::parse(readWholeFile(dir.file("v.json")));
    expectRunRecord(v["provenance"]);
    ASSERT_EQ(v["cases"].size(), 2u);
    std::string shaders;
    for (const json& c : v["cases"]) {
        EXPECT_EQ(c["provenance"]["scene.file"], scene);
        EXPECT_EQ(c["provenance"]["scene.sha256"], hash);
        EXPECT_EQ(c["provenance"]["shader.sha256"].get<std::string>().size(), 64u);
        shaders += c["provenance"]["shader.sha256"].get<std::string>() + " ";
    }
    EXPECT_NE(v["cases"][0]["provenance"]["shader.sha256"], v["cases"][1]["provenance"]["shader.sha256"]) << shaders;

    const std::string junit = readWholeFile(dir.file("v.xml"));
    EXPECT_NE(junit.find("<property name=\"shadecheck.provenance.phong.scene.sha256\" value=\"" + hash + "\"/>"),
              std::string::npos) << junit;
    EXPECT_NE(junit.find("<property name=\"shadecheck.provenance.gl.renderer\" value=\""), std::string::npos) << junit;
    if (runCommand("command -v xmllint").exitCode == 0) {
        const CommandResult valid = runCommand("xmllint --noout --schema '" SHADECHECK_SOURCE_DIR
                                               "/tests/junit.xsd' '" + dir.file("v.xml") + "'");
        EXPECT_EQ(valid.exitCode, 0) << valid.err;
    }

    const std::string page = readWholeFile(dir.file("page/index.html"));
    const std::size_t section = page.find("<section id=\"provenance\">");
    ASSERT_NE(section, std::string::npos);
    EXPECT_NE(page.find("<th>scene.sha256</th><td>" + hash + "</td>", section), std::string::npos);
    EXPECT_NE(page.find("<th>embree.version</th>", section), std::string::npos);
}

TEST(ProvenanceCli, ChangingTheSceneChangesItsRecordedHash) {
    TempDir dir("provenance-change");
    std::string hashes[2];
    for (int i = 0; i < 2; ++i) {
        const std::string scene = sceneCopy(dir, i == 0 ? "" : "# a comment changes the bytes, not the picture\n");
        ASSERT_EQ(shadecheck("verify '" + scene + "' --modes phong --size 16x16 --quiet --json '" + dir.file("v.json") + "'").exitCode, 0);
        hashes[i] = json::parse(readWholeFile(dir.file("v.json")))["cases"][0]["provenance"]["scene.sha256"];
        EXPECT_EQ(hashes[i], sha256sum(scene));
    }
    EXPECT_NE(hashes[0], hashes[1]);
}

// A scene that does not parse still has bytes: its not-run cases record their hash.
TEST(ProvenanceCli, ASceneNotRunStillRecordsItsFile) {
    TempDir dir("provenance-bad");
    const std::string bad = dir.write("bad.scene", "size 8 8\nsphere 0 0 nonsense 1\n");
    ASSERT_EQ(shadecheck("verify '" + bad + "' --quiet --json '" + dir.file("v.json") + "'").exitCode, 4);
    const json v = json::parse(readWholeFile(dir.file("v.json")));
    expectRunRecord(v["provenance"]);
    EXPECT_EQ(v["cases"][0]["provenance"]["scene.sha256"], sha256sum(bad));
}

TEST(ProvenanceCli, RendersCarryTheRecordInTheirExrHeader) {
    TempDir dir("provenance-render");
    const std::string scene = sceneCopy(dir);
    const std::string hash = sha256sum(scene);
    ASSERT_EQ(shadecheck("render '" + scene + "' --size 16x16 --engine raster --shading phong -o '" + dir.file("r.exr") + "'").exitCode, 0);
    ASSERT_EQ(shadecheck("render '" + scene + "' --size 16x16 --engine trace --shading exact -o '" + dir.file("t.exr") + "'").exitCode, 0);
    const auto raster = shadecheck::image::readExr(dir.file("r.exr")).metadata();
    const auto trace = shadecheck::image::readExr(dir.file("t.exr")).metadata();
    EXPECT_EQ(raster.at("provenance:scene.sha256"), hash);
    EXPECT_EQ(trace.at("provenance:scene.sha256"), hash);
    EXPECT_EQ(raster.at("provenance:shader.sha256").size(), 64u);
    EXPECT_NE(raster.at("provenance:gl.version").find("Mesa"), std::string::npos);
    EXPECT_FALSE(raster.contains("provenance:embree.version"));  // each frame names its own engine
    EXPECT_FALSE(trace.at("provenance:embree.version").empty());
    EXPECT_FALSE(trace.contains("provenance:gl.renderer"));
    EXPECT_EQ(raster.at("provenance:shadecheck.commit"), trace.at("provenance:shadecheck.commit"));

    // compare records both inputs: sha256sum of each file, and what their headers said.
    ASSERT_EQ(shadecheck("compare '" + dir.file("t.exr") + "' '" + dir.file("r.exr") + "' --json '" + dir.file("c.json") + "' --fail 1").exitCode, 0);
    const json c = json::parse(readWholeFile(dir.file("c.json")));
    EXPECT_EQ(c["inputs"]["reference"]["path"], dir.file("t.exr"));
    EXPECT_EQ(c["inputs"]["reference"]["sha256"], sha256sum(dir.file("t.exr")));
    EXPECT_EQ(c["inputs"]["test"]["sha256"], sha256sum(dir.file("r.exr")));
    EXPECT_NE(c["inputs"]["reference"]["sha256"], c["inputs"]["test"]["sha256"]);
    EXPECT_EQ(c["inputs"]["test"]["attributes"]["provenance:scene.sha256"], hash);
    EXPECT_EQ(c["inputs"]["test"]["attributes"]["shadecheck:engine"], "raster");
    EXPECT_TRUE(c["provenance"].contains("shadecheck.commit"));
    EXPECT_FALSE(c["provenance"].contains("gl.renderer"));  // compare runs no engine
}

// The other JSON results: the sweep's, the highlight law's and mutate's.
TEST(ProvenanceCli, SweepLawAndMutateRecordTheRunAndTheScene) {
    TempDir dir("provenance-others");
    const std::string scene = sceneCopy(dir);
    const std::string hash = sha256sum(scene);
    ASSERT_EQ(shadecheck("sweep '" + scene + "' --tessellation 2 --repeat 1 --size 16x16 --json '" + dir.file("s.json") + "'").exitCode, 0);
    const json sweep = json::parse(readWholeFile(dir.file("s.json")));
    expectRunRecord(sweep["provenance"]);
    EXPECT_EQ(sweep["provenance"]["scene.sha256"], hash);

    const std::string sphere = dir.write("sphere.scene", readWholeFile(SHADECHECK_SOURCE_DIR "/scenes/catalog/artifacts/missed-highlight.scene"));
    ASSERT_EQ(shadecheck("sweep '" + sphere + "' --shininess 10 --tessellation 4 --size 16x16 --json '" + dir.file("l.json") + "'").exitCode, 0);
    const json law = json::parse(readWholeFile(dir.file("l.json")));
    expectRunRecord(law["provenance"]);
    EXPECT_EQ(law["provenance"]["scene.sha256"], sha256sum(sphere));

    ASSERT_EQ(shadecheck("mutate '" + sphere + "' --mutants ndotl-not-clamped --size 32x32 --json '" + dir.file("m.json") + "'").exitCode, 0);
    const json mutate = json::parse(readWholeFile(dir.file("m.json")));
    expectRunRecord(mutate["provenance"]);
    EXPECT_EQ(mutate["scenes"][0]["sha256"], sha256sum(sphere));
}

// verify's JSON without what may differ between two runs of the same cases.
json figuresOf(json result) {
    result.erase("provenance");
    for (json& c : result["cases"]) {
        c.erase("provenance");
        c.erase("timings_ms");
    }
    return result;
}

// cli/huge_pages.h: a rendering command starts over with glibc's malloc on huge pages
// where the kernel gives them on advice; the record says so, the figures do not change,
// SHADECHECK_HUGE_PAGES=0 keeps the process as it was, a user's own tunables are kept,
// and a command that renders nothing (compare) is not started twice.
TEST(ProvenanceCli, RenderingCommandsRunOnHugePagesWhereTheKernelWaitsForAdvice) {
#if defined(__SANITIZE_ADDRESS__)
    GTEST_SKIP() << "AddressSanitizer's malloc takes no glibc tunable, so the command does not start over";
#endif
    if (std::getenv("GLIBC_TUNABLES") != nullptr) GTEST_SKIP() << "GLIBC_TUNABLES is set around the test";
    TempDir dir("provenance-huge-pages");
    const std::string scene = sceneCopy(dir);
    auto verifyWith = [&](const std::string& environment, const std::string& name) {
        const CommandResult run = runCommand(environment + " " + binary + " verify '" + scene +
                                             "' --modes flat,phong --size 32x32 --json '" + dir.file(name) + "'");
        EXPECT_EQ(run.exitCode, 0) << run.out << run.err;
        return json::parse(readWholeFile(dir.file(name)));
    };
    const json advised = verifyWith("", "advised.json");
    if (advised["provenance"]["host.transparent_hugepage"] != "madvise") {
        GTEST_SKIP() << "the kernel's transparent huge pages are "
                     << advised["provenance"]["host.transparent_hugepage"] << ", not madvise";
    }
    EXPECT_EQ(advised["provenance"]["host.glibc_tunables"], "glibc.malloc.hugetlb=1");

    const json kept = verifyWith("SHADECHECK_HUGE_PAGES=0", "kept.json");
    EXPECT_EQ(kept["provenance"]["host.glibc_tunables"], "none");
    EXPECT_EQ(figuresOf(advised), figuresOf(kept));

    const json users = verifyWith("GLIBC_TUNABLES=glibc.malloc.arena_max=2", "users.json");
    EXPECT_EQ(users["provenance"]["host.glibc_tunables"], "glibc.malloc.arena_max=2:glibc.malloc.hugetlb=1");
    const json chosen = verifyWith("GLIBC_TUNABLES=glibc.malloc.hugetlb=0", "chosen.json");
    EXPECT_EQ(chosen["provenance"]["host.glibc_tunables"], "glibc.malloc.hugetlb=0");

    ASSERT_EQ(shadecheck("render '" + scene + "' --size 16x16 --engine trace --shading phong -o '" + dir.file("t.exr") + "'").exitCode, 0);
    EXPECT_EQ(shadecheck::image::readExr(dir.file("t.exr")).metadata().at("provenance:host.glibc_tunables"),
              "glibc.malloc.hugetlb=1");
    ASSERT_EQ(shadecheck("compare '" + dir.file("t.exr") + "' '" + dir.file("t.exr") + "' --json '" + dir.file("c.json") + "'").exitCode, 0);
    EXPECT_EQ(json::parse(readWholeFile(dir.file("c.json")))["provenance"]["host.glibc_tunables"], "none");
}

}  // namespace
