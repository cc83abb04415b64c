// End-to-end tests of `shadecheck verify`: comparisons, gates, exit codes and outputs.
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>
#include <tuple>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "image/exr_io.h"
#include "support/run_command.h"
#include "support/temp_dir.h"

namespace {

using shadecheck::test_support::CommandResult;
using shadecheck::test_support::readWholeFile;
using shadecheck::test_support::runCommand;
using shadecheck::test_support::TempDir;

const std::string binary = SHADECHECK_BINARY;
const std::string catalog = std::string(SHADECHECK_SOURCE_DIR) + "/scenes/catalog/";
const std::string missedHighlight = catalog + "artifacts/missed-highlight.scene";
const std::string quad = catalog + "analytic/quad-directional.scene";

CommandResult shadecheck(const std::string& arguments) { return runCommand(binary + " " + arguments); }

// A small hw3 scene: a sphere over a floor under a point light. hw3 calls for shadows,
// which the rasterizer cannot show.
const char* shadowScene = R"(size 64 48
camera 0 -4 3  0 0 0  0 0 1  40
point 1 -1 4  1 1 1
ambient 0.1 0.1 0.1
diffuse 0.6 0.6 0.6
specular 0 0 0
maxdepth 1
vertex -3 -3 0
vertex 3 -3 0
vertex 3 3 0
vertex -3 3 0
tri 0 1 2
tri 0 2 3
diffuse 0.2 0.4 0.8
specular 0.5 0.5 0.5
shininess 30
sphere 0 0 1 0.7
)";

TEST(CliVerify, TheCatalogArtifactPassesItsGatesInEveryMode) {
    TempDir dir("verify-catalog");
    CommandResult r = shadecheck("verify " + missedHighlight + " --size 200x200 --json " + dir.file("v.json"));
    EXPECT_EQ(r.exitCode, 0) << r.out << r.err;
    EXPECT_NE(r.out.find("PASS  " + missedHighlight + " [flat]"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("ok   model.missed_highlight.count >= 1: measured 1"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("PASS: 3 cases, 3 passed"), std::string::npos) << r.out;

    nlohmann::json j = nlohmann::json::parse(readWholeFile(dir.file("v.json")));
    EXPECT_EQ(j["schema"], "shadecheck.verify");
    ASSERT_EQ(j["cases"].size(), 3u);
    const nlohmann::json& gouraud = j["cases"][1];
    EXPECT_EQ(gouraud["name"], "gouraud");
    EXPECT_EQ(gouraud["comparisons"]["implementation"]["reference"], "trace gouraud");
    EXPECT_EQ(gouraud["comparisons"]["model"]["reference"], "trace exact");
    EXPECT_EQ(gouraud["comparisons"]["model"]["result"]["detectors"]["missed_highlight"]["count"], 1);
    // Gates in order: the budget on interior and on seams, the NaN check, then the
    // scene's expect lines.
    ASSERT_GE(gouraud["gates"].size(), 5u);
    EXPECT_EQ(gouraud["gates"][0]["metric"], "interior.excess");
    EXPECT_NE(gouraud["gates"][0]["origin"].get<std::string>().find("budget"), std::string::npos);
    EXPECT_EQ(gouraud["gates"][1]["metric"], "seam.excess");
    EXPECT_EQ(gouraud["gates"][2]["metric"], "non_finite_values");
    EXPECT_EQ(gouraud["gates"][3]["origin"], missedHighlight + ":" + "26:1");
    for (const char* stage : {"raster", "trace", "compare"}) EXPECT_TRUE(gouraud["timings_ms"].contains(stage)) << stage;
}

TEST(CliVerify, GatesDecideTheExitCode) {
    const std::string base = "verify " + quad + " --size 48x48 --modes phong ";
    EXPECT_EQ(shadecheck(base + "--gate 'interior.max<=1e-3'").exitCode, 0);
    CommandResult fail = shadecheck(base + "--gate 'model.overall.max<1e-12'");
    EXPECT_EQ(fail.exitCode, 2) << fail.out;
    EXPECT_NE(fail.out.find("FAIL model.overall.max < 1e-12: measured"), std::string::npos) << fail.out;
    CommandResult warn = shadecheck(base + "--warn-gate 'overall.max<1e-12'");
    EXPECT_EQ(warn.exitCode, 1) << warn.out;
    EXPECT_NE(warn.out.find("WARN implementation.overall.max < 1e-12"), std::string::npos) << warn.out;
    EXPECT_EQ(shadecheck(base + "--warn-gate 'overall.max<1e-12' --gate 'model.overall.max<1e-12'").exitCode, 2)
        << "fail outweighs warn";
    // No comparison "effects" in a scene that leaves no effect out: breached, not passed.
    CommandResult absent = shadecheck(base + "--gate 'effects.overall.max<=1'");
    EXPECT_EQ(absent.exitCode, 2) << absent.out;
    EXPECT_NE(absent.out.find("no comparison 'effects'"), std::string::npos) << absent.out;
}

TEST(CliVerify, BadOptionsAreInputErrorsThatWriteNothing) {
    TempDir dir("verify-errors");
    const std::string outputs = " --json " + dir.file("v.json") + " --junit " + dir.file("v.xml");
    CommandResult unknown = shadecheck("verify " + quad + " --gate 'interior.maximum<=1'" + outputs);
    EXPECT_EQ(unknown.exitCode, 4);
    EXPECT_NE(unknown.err.find("unknown gate metric 'interior.maximum'"), std::string::npos) << unknown.err;
    CommandResult comparison = shadecheck("verify " + quad + " --gate 'modle.interior.max<=1'" + outputs);
    EXPECT_EQ(comparison.exitCode, 4);
    EXPECT_NE(comparison.err.find("no comparison 'modle'"), std::string::npos) << comparison.err;
    EXPECT_EQ(shadecheck("verify " + quad + " --gate interior.max" + outputs).exitCode, 4);
    EXPECT_EQ(shadecheck("verify " + quad + " --modes exact" + outputs).exitCode, 4);
    EXPECT_EQ(shadecheck("verify " + dir.file("missing.scene")).exitCode, 4);
    EXPECT_FALSE(std::filesystem::exists(dir.file("v.json")));
    EXPECT_FALSE(std::filesystem::exists(dir.file("v.xml")));
}

// Issue 14: a batch keeps going past a scene that does not parse or whose OBJ is
// missing; each becomes a case per mode with verdict error and its located message,
// in every report; the run exits 4, even though another scene failed.
TEST(CliVerify, ABatchRunsPastBadScenesAndRecordsThemInEveryReport) {
    TempDir dir("verify-batch");
    const std::string parse = dir.write("parse.scene", "size 10 10\nsphere 0 0 0\n");
    const std::string obj = dir.write("obj.scene", "size 10 10\ncamera 0 0 5 0 0 0 0 1 0 45\nobj missing.obj\n");
    const std::string failing = dir.write("failing.scene", readWholeFile(quad) + "\nexpect phong interior.max < 0\n");
    const std::string parseError = parse + ":2:14: 'sphere' takes 4 numbers (x y z r), got 3";
    const std::string objError = obj + ":3:5: 'obj': " + dir.file("missing.obj") + ": no such file";
    CommandResult r = shadecheck("verify " + quad + " " + parse + " " + obj + " " + failing +
                                 " --size 32x32 --modes flat,phong --json " + dir.file("v.json") + " --junit " +
                                 dir.file("v.xml") + " --html " + dir.file("html"));
    EXPECT_EQ(r.exitCode, 4) << r.out << r.err;
    // stderr: each bad scene's one line, as it was read.
    EXPECT_EQ(r.err, parseError + "\n" + objError + "\n");
    // The text: the good scene verified, the bad ones said not run, the counts.
    EXPECT_NE(r.out.find("PASS  " + quad + " [phong]"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("ERROR  " + parse + " [flat]\n  not run: " + parseError + "\n"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("FAIL  " + failing + " [phong]"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("ERROR: 8 cases, 3 passed, 0 warned, 1 failed, 4 not run (input error)\n"), std::string::npos)
        << r.out;

    const nlohmann::json j = nlohmann::json::parse(readWholeFile(dir.file("v.json")));
    EXPECT_EQ(j["verdict"], "error");
    ASSERT_EQ(j["cases"].size(), 8u);
    EXPECT_EQ(j["cases"][0]["verdict"], "pass");
    EXPECT_TRUE(j["cases"][0]["error"].is_null());
    for (const auto& [index, scene, message] : {std::tuple{2, parse, parseError}, std::tuple{3, parse, parseError},
                                                std::tuple{4, obj, objError}, std::tuple{5, obj, objError}}) {
        const nlohmann::json& c = j["cases"][index];
        EXPECT_EQ(c["suite"], scene);
        EXPECT_EQ(c["name"], index % 2 == 0 ? "flat" : "phong");
        EXPECT_EQ(c["verdict"], "error");
        EXPECT_EQ(c["error"], message);
        EXPECT_TRUE(c["comparisons"].empty());
        EXPECT_TRUE(c["gates"].empty());
    }
    EXPECT_EQ(j["cases"][7]["verdict"], "fail");

    const std::string xml = readWholeFile(dir.file("v.xml"));
    EXPECT_NE(xml.find("tests=\"8\" failures=\"1\" errors=\"4\""), std::string::npos) << xml;
    EXPECT_NE(xml.find("<error type=\"input\" message=\"" + parse + ":2:14: &apos;sphere&apos; takes 4 numbers"),
              std::string::npos)
        << xml;
    EXPECT_NE(xml.find("<error type=\"input\" message=\"" + obj + ":3:5: &apos;obj&apos;: " + dir.file("missing.obj") +
                       ": no such file\""),
              std::string::npos)
        << xml;

    const std::string page = readWholeFile(dir.file("html/index.html"));
    const std::string open = "<script type=\"application/json\" id=\"report-data\">";
    const std::size_t start = page.find(open);
    ASSERT_NE(start, std::string::npos);
    const nlohmann::json data =
        nlohmann::json::parse(page.substr(start + open.size(), page.find("</script>", start) - start - open.size()));
    ASSERT_EQ(data["cases"].size(), 8u);
    EXPECT_EQ(data["verdict"], "error");
    EXPECT_EQ(data["counts"]["error"], 4);
    EXPECT_EQ(data["cases"][4]["verdict"], "error");
    EXPECT_EQ(data["cases"][4]["error"], objError);
    EXPECT_TRUE(data["cases"][4]["frames"].is_null());
    EXPECT_FALSE(data["cases"][0]["frames"].is_null()) << "the good scene is drawn";
}

// A scene's error quotes its words, and a word may hold bytes that are not UTF-8 (a
// Latin-1 file): the reports stay valid (each such byte U+FFFD) instead of the JSON
// writer's exception ending the run as an internal error (exit 5).
TEST(CliVerify, ReportsStayValidWhenAMessageIsNotUtf8) {
    TempDir dir("verify-utf8");
    const std::string latin1 = dir.write("latin1.scene", "size 8 8\nfr\xe9quence 1\n");
    CommandResult r = shadecheck("verify " + quad + " " + latin1 + " --size 16x16 --modes phong --json " +
                                 dir.file("v.json") + " --html " + dir.file("html"));
    EXPECT_EQ(r.exitCode, 4) << r.out << r.err;
    const nlohmann::json j = nlohmann::json::parse(readWholeFile(dir.file("v.json")));  // throws on bad UTF-8
    EXPECT_EQ(j["cases"][1]["error"], latin1 + ":2:1: unknown command 'fr\xef\xbf\xbdquence'");
    const std::string page = readWholeFile(dir.file("html/index.html"));
    EXPECT_NE(page.find("unknown command 'fr\xef\xbf\xbdquence'"), std::string::npos);
    EXPECT_EQ(page.find("fr\xe9"), std::string::npos);
}

TEST(CliVerify, EffectsTheRasterizerLacksAreLeftOutAndMeasuredApart) {
    TempDir dir("verify-effects");
    std::string scene = dir.write("shadow.scene", shadowScene);
    CommandResult r = shadecheck("verify " + scene + " --modes phong --json " + dir.file("v.json"));
    EXPECT_EQ(r.exitCode, 0) << r.out << r.err;
    EXPECT_NE(r.out.find("left out of the traced images (the rasterizer cannot show them): shadows"),
              std::string::npos)
        << r.out;
    nlohmann::json j = nlohmann::json::parse(readWholeFile(dir.file("v.json")));
    const nlohmann::json& effects = j["cases"][0]["comparisons"]["effects"];
    EXPECT_EQ(effects["reference"], "trace exact with shadows");
    EXPECT_GT(effects["result"]["overall"]["max"]["error"].get<double>(), 0.1) << "the sphere's shadow on the floor";

    // Asked to trace the shadows too, the implementation error is no longer rounding:
    // the budget gate catches it.
    CommandResult all = shadecheck("verify " + scene + " --modes phong --effects all");
    EXPECT_EQ(all.exitCode, 2) << all.out;
    EXPECT_NE(all.out.find("FAIL implementation.interior.excess <="), std::string::npos) << all.out;
}

TEST(CliVerify, JunitHasOneTestCasePerSceneAndMode) {
    TempDir dir("verify-junit");
    CommandResult r = shadecheck("verify " + quad + " " + missedHighlight + " --size 64x64 --modes gouraud,phong " +
                                 "--gate 'model.missed_highlight.count==0' --junit " + dir.file("v.xml") +
                                 " --junit-root " + catalog);
    EXPECT_EQ(r.exitCode, 2) << "Gouraud misses the highlight: " << r.out;
    std::string xml = readWholeFile(dir.file("v.xml"));
    EXPECT_NE(xml.find("<testsuites name=\"shadecheck verify\" tests=\"4\" failures=\"1\""), std::string::npos) << xml;
    EXPECT_NE(xml.find("<testcase classname=\"artifacts/missed-highlight.scene\" name=\"gouraud\""), std::string::npos)
        << xml;
    EXPECT_NE(xml.find("<failure type=\"gate\" message=\"1 gate failed\">model.missed_highlight.count == 0: "
                       "measured 1 (--gate)"),
              std::string::npos)
        << xml;
}

TEST(CliVerify, HeatmapsAndDiffsOfTheModelErrorOnePerCase) {
    TempDir dir("verify-pictures");
    CommandResult r = shadecheck("verify " + missedHighlight + " " + quad + " --size 64x64 --modes gouraud,phong" +
                                 " --heatmap " + dir.file("h.png") + " --diff " + dir.file("d.exr"));
    EXPECT_EQ(r.exitCode, 0) << r.out << r.err;
    for (const char* scene : {"missed-highlight", "quad-directional"}) {
        for (const char* mode : {"gouraud", "phong"}) {
            std::string stem = std::string(".") + scene + "." + mode;
            EXPECT_TRUE(std::filesystem::exists(dir.file("h" + stem + ".png"))) << stem;
            EXPECT_TRUE(std::filesystem::exists(dir.file("d" + stem + ".exr"))) << stem;
        }
    }
    // One case: the name as given. The diff is the model comparison: its error channel
    // and the compare of the two renders agree on the largest error.
    CommandResult one = shadecheck("verify " + quad + " --size 32x32 --modes flat --diff " + dir.file("one.exr") +
                                   " --json " + dir.file("one.json"));
    ASSERT_EQ(one.exitCode, 0) << one.out << one.err;
    nlohmann::json j = nlohmann::json::parse(readWholeFile(dir.file("one.json")));
    double modelMax = j["cases"][0]["comparisons"]["model"]["result"]["overall"]["max"]["error"].get<double>();
    EXPECT_GT(modelMax, 0.01) << "flat shading's facets against the true quad's specular";
    shadecheck::image::Frame diff = shadecheck::image::readExr(dir.file("one.exr"));
    std::span<const float> error = diff.channel("error");
    EXPECT_FLOAT_EQ(*std::max_element(error.begin(), error.end()), static_cast<float>(modelMax));
    EXPECT_TRUE(diff.hasChannel("class"));

    CommandResult bad = shadecheck("verify " + quad + " --size 32x32 --modes flat --heatmap " +
                                   dir.file("missing/h.png"));
    EXPECT_EQ(bad.exitCode, 4);
    EXPECT_NE(bad.err.find("missing/h.png"), std::string::npos) << bad.err;
}

}  // namespace
