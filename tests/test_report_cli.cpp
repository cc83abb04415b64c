// End-to-end tests of `shadecheck report` and `verify --html`: the page written, what
// its data holds (cases, animation, sweep figure), exit codes and refusals.
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "support/run_command.h"

namespace {

using shadecheck::test_support::CommandResult;
using shadecheck::test_support::readWholeFile;
using shadecheck::test_support::runCommand;
using nlohmann::json;
namespace fs = std::filesystem;

const std::string binary = SHADECHECK_BINARY;
const std::string catalog = std::string(SHADECHECK_SOURCE_DIR) + "/scenes/catalog/";
const std::string missedHighlight = catalog + "artifacts/missed-highlight.scene";
const std::string smear = catalog + "artifacts/highlight-smear.scene";

CommandResult shadecheck(const std::string& arguments) { return runCommand(binary + " " + arguments); }

class ReportDir : public ::testing::Test {
protected:
    void SetUp() override {
        dir = fs::temp_directory_path() /
              ("shadecheck-report-" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()) +
               "-" + std::to_string(::getpid()));
        fs::remove_all(dir);
    }
    void TearDown() override { fs::remove_all(dir); }

    json data() const {
        const std::string page = readWholeFile(dir / "index.html");
        const std::string open = "<script type=\"application/json\" id=\"report-data\">";
        const std::size_t start = page.find(open);
        EXPECT_NE(std::string::npos, start);
        const std::size_t end = page.find("</script>", start);
        return json::parse(page.substr(start + open.size(), end - start - open.size()));
    }

    fs::path dir;
};

TEST_F(ReportDir, WritesOnePageWithEveryCaseAndTheOrbit) {
    CommandResult r = shadecheck("report " + missedHighlight + " " + smear +
                                 " --size 64x64 --modes gouraud,phong --orbit-light 3 -o " + dir.string());
    ASSERT_EQ(0, r.exitCode) << r.out << r.err;
    EXPECT_NE(std::string::npos, r.out.find("report: " + (dir / "index.html").string())) << r.out;
    EXPECT_NE(std::string::npos, r.out.find("PASS"));
    const json d = data();
    ASSERT_EQ(4u, d["cases"].size());
    EXPECT_EQ("pass", d["verdict"]);
    ASSERT_EQ(2u, d["suites"].size());
    EXPECT_EQ(missedHighlight, d["suites"][0]["name"]);
    EXPECT_EQ(json::array({0, 1}), d["suites"][0]["cases"]);
    EXPECT_EQ("gouraud", d["cases"][0]["name"]);
    // The model comparison is drawn: raster against trace exact, the missed highlight listed.
    const json& frames = d["cases"][0]["frames"];
    EXPECT_EQ("model", frames["comparison"]);
    EXPECT_EQ("raster gouraud", frames["testName"]);
    EXPECT_EQ("trace exact", frames["referenceName"]);
    EXPECT_EQ(64, frames["width"]);
    ASSERT_GE(frames["regions"].size(), 1u);
    EXPECT_EQ("missed", frames["regions"][0]["kind"]);
    // trace exact is the reference of both modes: stored once.
    EXPECT_EQ(frames["reference"], d["cases"][1]["frames"]["reference"]);
    // The orbit: Gouraud and Phong, color and specular, three frames each, with a caption per frame.
    for (const json& suite : d["suites"]) {
        ASSERT_EQ(1u, suite["animations"].size());
        const json& a = suite["animations"][0];
        EXPECT_EQ(json::array({"raster gouraud", "raster phong", "gouraud: specular term", "phong: specular term"}),
                  a["tracks"]);
        // Cropped to where the highlights go, at most the frame.
        ASSERT_EQ(4u, a["crop"].size());
        EXPECT_EQ(a["crop"][2].get<int>() - a["crop"][0].get<int>() + 1, a["width"]);
        EXPECT_LE(a["width"].get<int>(), 64);
        // The caption's claims are the frames' peaks; the title says which level and why.
        EXPECT_TRUE(a["caption"].get<std::string>().starts_with("Over the orbit Gouraud's peak specular is "))
            << a["caption"];
        EXPECT_NE(std::string::npos, a["title"].get<std::string>().find("tessellation ")) << a["title"];
        ASSERT_EQ(3u, a["frames"].size());
        EXPECT_EQ(4u, a["frames"][0].size());
        EXPECT_NE(std::string::npos, a["captions"][0].get<std::string>().find("-75.00 degrees"));
        EXPECT_NE(std::string::npos, a["captions"][2].get<std::string>().find("75.00 degrees"));
        EXPECT_TRUE(suite["figures"].empty());
    }
}

TEST_F(ReportDir, OrbitTessellationOnlyCoarsens) {
    // The teapot (level 12) is orbited at level 4; the sphere (level 3) keeps its own.
    CommandResult r = shadecheck("report " + catalog + "lecture/mytest3.scene " + missedHighlight +
                                 " --size 64x48 --modes phong --orbit-light 2 --orbit-tessellation 4 -q -o " +
                                 dir.string());
    ASSERT_EQ(0, r.exitCode) << r.out << r.err;
    const json d = data();
    const std::string teapot = d["suites"][0]["animations"][0]["title"];
    const std::string sphere = d["suites"][1]["animations"][0]["title"];
    EXPECT_NE(std::string::npos, teapot.find("tessellation 4 (--orbit-tessellation, coarser than the cases above)"))
        << teapot;
    EXPECT_NE(std::string::npos, sphere.find("tessellation 3")) << sphere;
    EXPECT_EQ(std::string::npos, sphere.find("coarser")) << sphere;
    EXPECT_EQ(4, shadecheck("report " + missedHighlight + " --orbit-light 2 --orbit-tessellation 0 -o " + dir.string())
                     .exitCode);
}

TEST_F(ReportDir, SweepAddsItsPlot) {
    CommandResult r =
        shadecheck("report " + missedHighlight + " --size 64x64 --modes gouraud --sweep -q -o " + dir.string());
    ASSERT_EQ(0, r.exitCode) << r.out << r.err;
    const json d = data();
    ASSERT_EQ(1u, d["suites"][0]["figures"].size());
    const std::string svg = d["suites"][0]["figures"][0]["svg"];
    EXPECT_TRUE(svg.starts_with("<svg"));
    EXPECT_NE(std::string::npos, svg.find("gouraud"));
    EXPECT_TRUE(d["suites"][0]["animations"].empty());
}

TEST_F(ReportDir, ExitCodeIsTheRunsVerdict) {
    // A gate that cannot hold: every case fails, and the page says so.
    const fs::path scene = fs::temp_directory_path() / ("shadecheck-report-gate-" + std::to_string(::getpid()) + ".scene");
    std::ofstream(scene) << readWholeFile(missedHighlight) << "\nexpect phong interior.max < 0\n";
    CommandResult r = shadecheck("report " + scene.string() + " --size 32x32 --modes phong -o " + dir.string());
    fs::remove(scene);
    EXPECT_EQ(2, r.exitCode) << r.out << r.err;
    EXPECT_EQ("fail", data()["verdict"]);
}

TEST_F(ReportDir, VerifyWritesThePageWithHtml) {
    CommandResult r = shadecheck("verify " + missedHighlight + " --size 64x64 --modes flat,gouraud --html " + dir.string());
    ASSERT_EQ(0, r.exitCode) << r.out << r.err;
    EXPECT_NE(std::string::npos, r.out.find("report: " + (dir / "index.html").string()));
    const json d = data();
    ASSERT_EQ(2u, d["cases"].size());
    EXPECT_EQ("flat", d["cases"][0]["name"]);
    EXPECT_EQ(64, d["cases"][1]["frames"]["height"]);
}

TEST_F(ReportDir, BadOptionsWriteNothing) {
    EXPECT_EQ(4, shadecheck("report " + missedHighlight + " --orbit-light 0 -o " + dir.string()).exitCode);
    EXPECT_EQ(4, shadecheck("report " + missedHighlight).exitCode) << "-o is required";
    EXPECT_EQ(4, shadecheck("report " + missedHighlight + " --modes shiny -o " + dir.string()).exitCode);
    EXPECT_FALSE(fs::exists(dir));
}

// Issue 14: a scene that cannot be read is on the page as its cases, verdict error with
// the reason; the other scenes and their extras still run; the exit code is 4.
TEST_F(ReportDir, AMissingSceneIsOnThePageAndTheOthersRun) {
    CommandResult r = shadecheck("report " + missedHighlight + " nowhere.scene --size 32x32 --modes phong --sweep -o " +
                                 dir.string());
    EXPECT_EQ(4, r.exitCode) << r.out << r.err;
    EXPECT_EQ("nowhere.scene: cannot open the scene file\n", r.err);
    EXPECT_NE(std::string::npos, r.out.find("ERROR: 2 cases, 1 passed, 0 warned, 0 failed, 1 not run")) << r.out;
    const json d = data();
    ASSERT_EQ(2u, d["cases"].size());
    EXPECT_EQ("error", d["verdict"]);
    EXPECT_EQ("pass", d["cases"][0]["verdict"]);
    EXPECT_EQ("nowhere.scene", d["cases"][1]["suite"]);
    EXPECT_EQ("error", d["cases"][1]["verdict"]);
    EXPECT_EQ("nowhere.scene: cannot open the scene file", d["cases"][1]["error"]);
    ASSERT_EQ(2u, d["suites"].size());
    EXPECT_EQ(1u, d["suites"][0]["figures"].size()) << "the good scene's sweep";
    EXPECT_TRUE(d["suites"][1]["figures"].empty());
}

}  // namespace
