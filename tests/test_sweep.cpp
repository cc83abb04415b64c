// Tests of the accuracy-vs-time sweep (verify/sweep.h): its Pareto front, its target
// query, its reports and plots, end to end through `shadecheck sweep`, and the
// highlight law's direction.
#include <cmath>
#include <filesystem>
#include <numbers>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "report/svg_plot.h"
#include "support/run_command.h"
#include "support/temp_dir.h"
#include "verify/highlight_law.h"
#include "verify/sweep.h"

namespace shadecheck::verify {
namespace {

using test_support::readWholeFile;
using test_support::runCommand;
using test_support::TempDir;

SweepRow row(scenes::ShadingMode mode, int level, double ms, double rms) {
    SweepRow r;
    r.mode = mode;
    r.level = level;
    r.rasterMs = ms;
    r.overall.rms = rms;
    r.interior.rms = rms / 2;
    return r;
}

Sweep sample() {
    using M = scenes::ShadingMode;
    Sweep s;
    s.scene = "x.scene";
    s.options.modes = {M::gouraud, M::phong};
    s.options.levels = {4, 16};
    s.rows = {row(M::gouraud, 4, 1.0, 0.10), row(M::gouraud, 16, 3.0, 0.05),
              row(M::phong, 4, 2.0, 0.02), row(M::phong, 16, 6.0, 0.02)};
    return s;
}

TEST(Sweep, TheParetoFrontKeepsWhatNothingBeatsInTimeAndError) {
    Sweep s = sample();
    markParetoFront(s, "overall.rms");
    EXPECT_TRUE(s.rows[0].paretoOptimal) << "fastest";
    EXPECT_FALSE(s.rows[1].paretoOptimal) << "phong 4 is faster and more accurate";
    EXPECT_TRUE(s.rows[2].paretoOptimal);
    EXPECT_FALSE(s.rows[3].paretoOptimal) << "as accurate as phong 4, slower";
}

TEST(Sweep, TheCheapestSettingWithinATarget) {
    Sweep s = sample();
    ASSERT_NE(cheapestWithin(s, "overall.rms", 0.05), nullptr);
    EXPECT_EQ(cheapestWithin(s, "overall.rms", 0.05)->level, 4);
    EXPECT_EQ(cheapestWithin(s, "overall.rms", 0.05)->mode, scenes::ShadingMode::phong);
    EXPECT_EQ(cheapestWithin(s, "overall.rms", 0.2)->mode, scenes::ShadingMode::gouraud);
    EXPECT_EQ(cheapestWithin(s, "overall.rms", 0.01), nullptr);
    EXPECT_EQ(cheapestWithin(s, "interior.rms", 0.01)->mode, scenes::ShadingMode::phong) << "interior is rms/2 here";
    EXPECT_THROW(errorOf(s.rows[0], "edge.rms"), std::invalid_argument);
}

TEST(Sweep, BadOptionsAreRejected) {
    SweepOptions o;
    o.levels = {0};
    EXPECT_THROW(validate(o), std::invalid_argument);
    o.levels = {4};
    o.repeat = 0;
    EXPECT_THROW(validate(o), std::invalid_argument);
    o.repeat = 1;
    o.modes.clear();
    EXPECT_THROW(validate(o), std::invalid_argument);
}

TEST(Sweep, CsvHasAHeaderAndARowPerSetting) {
    Sweep s = sample();
    markParetoFront(s, "overall.rms");
    std::string csv = toCsv(s);
    EXPECT_TRUE(csv.starts_with("mode,level,triangles,raster_ms,")) << csv;
    EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 5);
    EXPECT_NE(csv.find("\nphong,4,0,2,"), std::string::npos) << csv;
}

TEST(SvgPlot, LogAxesPlaceEveryPositivePointAndCountTheRest) {
    std::vector<report::PlotSeries> series{
        {"a", {{1, 1e-3, "2", false}, {10, 1e-4, "8", true}, {0, 1, "", false}}, false, true}};
    report::PlotAxes axes{"t", "time (ms)", "error", true, true, "front"};
    std::string svg = report::svgPlot(series, axes);
    EXPECT_TRUE(svg.starts_with("<svg xmlns=\"http://www.w3.org/2000/svg\"")) << svg;
    EXPECT_NE(svg.find(">1e-4</text>"), std::string::npos) << svg;
    EXPECT_NE(svg.find(">1e-3</text>"), std::string::npos);
    EXPECT_NE(svg.find("time (ms) [log]"), std::string::npos);
    EXPECT_NE(svg.find("1 point not shown"), std::string::npos) << "x = 0 cannot sit on a log axis";
    EXPECT_NE(svg.find("r=\"8\""), std::string::npos) << "the highlighted point is ringed";
    std::vector<report::PlotSeries> none{{"b", {{0, 0, "", false}}, false, true}};
    EXPECT_THROW(report::svgPlot(none, axes), std::invalid_argument);
}

TEST(HighlightLaw, TheLobeWidthAndTheVertexSpacing) {
    // cos(alpha)^n = 1/2 at the half width, to the small-angle approximation's accuracy.
    for (double n : {30.0, 300.0}) EXPECT_NEAR(std::pow(std::cos(lobeHalfWidth(n)), n), 0.5, 0.01) << n;
    EXPECT_DOUBLE_EQ(vertexSpacing(12), std::numbers::pi / 24);
}

const std::string binary = SHADECHECK_BINARY;
const std::string missedHighlight = std::string(SHADECHECK_SOURCE_DIR) + "/scenes/catalog/artifacts/missed-highlight.scene";

TEST(SweepCommand, WritesTheTableCsvJsonAndPlot) {
    TempDir dir("sweep");
    auto r = runCommand(binary + " sweep " + missedHighlight + " --size 64x64 --tessellation 2,8 --repeat 1" +
                        " --target-error 1 --csv " + dir.file("s.csv") + " --json " + dir.file("s.json") +
                        " --plot " + dir.file("s.svg"));
    ASSERT_EQ(r.exitCode, 0) << r.out << r.err;
    EXPECT_NE(r.out.find("cheapest with overall.rms <= 1:"), std::string::npos) << r.out;
    nlohmann::json j = nlohmann::json::parse(readWholeFile(dir.file("s.json")));
    EXPECT_EQ(j["schema"], "shadecheck.sweep");
    ASSERT_EQ(j["rows"].size(), 6u);
    // Gouraud at level 2 (48 triangles) misses the highlight; so the model error of
    // Phong at level 8 is smaller than flat's at level 2.
    EXPECT_EQ(j["rows"][2]["mode"], "gouraud");
    EXPECT_EQ(j["rows"][2]["triangles"], 48);
    EXPECT_LT(j["rows"][5]["overall"]["rms"].get<double>(), j["rows"][0]["overall"]["rms"].get<double>());
    EXPECT_TRUE(readWholeFile(dir.file("s.svg")).starts_with("<svg"));
    const std::string csv = readWholeFile(dir.file("s.csv"));
    EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 7) << csv;

    EXPECT_EQ(runCommand(binary + " sweep " + missedHighlight + " --tessellation 0").exitCode, 4);
    EXPECT_EQ(runCommand(binary + " sweep " + missedHighlight + " --metric edge.rms").exitCode, 4);
}

// A scene of hw2 triangles and a cube has the same meshes at every level: one row per
// mode, a note instead of a level to recommend, and a target nothing reaches is exit 1.
TEST(SweepCommand, SaysWhenTessellationDoesNotApply) {
    TempDir dir("sweep");
    const std::string quad = std::string(SHADECHECK_SOURCE_DIR) + "/scenes/catalog/analytic/quad-directional.scene";
    auto r = runCommand(binary + " sweep " + quad + " --size 32x32 --modes gouraud,phong --tessellation 2,4,8 --repeat 1" +
                        " --target-error 1 --json " + dir.file("s.json") + " --csv " + dir.file("s.csv"));
    ASSERT_EQ(r.exitCode, 0) << r.out << r.err;
    EXPECT_NE(r.out.find("tessellation does not apply: quad-directional.scene has no sphere or teapot"),
              std::string::npos)
        << r.out;
    EXPECT_EQ(r.out.find("at tessellation"), std::string::npos) << r.out;
    const nlohmann::json j = nlohmann::json::parse(readWholeFile(dir.file("s.json")));
    ASSERT_EQ(j["rows"].size(), 2u);
    EXPECT_TRUE(j["rows"][0]["level"].is_null());
    EXPECT_EQ(j["tessellation_applies"], false);
    EXPECT_TRUE(j["note"].is_string());
    EXPECT_NE(readWholeFile(dir.file("s.csv")).find("\ngouraud,,"), std::string::npos);

    r = runCommand(binary + " sweep " + quad + " --size 32x32 --modes phong --repeat 1 --target-error 1e-12");
    EXPECT_EQ(r.exitCode, 1) << r.out << r.err;
    EXPECT_NE(r.out.find("no setting reaches overall.rms <= 1e-12"), std::string::npos) << r.out;
    // A sphere scene sweeps every level.
    r = runCommand(binary + " sweep " + missedHighlight + " --size 32x32 --modes phong --tessellation 2,4 --repeat 1" +
                   " --json " + dir.file("t.json"));
    ASSERT_EQ(r.exitCode, 0) << r.out << r.err;
    EXPECT_EQ(nlohmann::json::parse(readWholeFile(dir.file("t.json")))["rows"].size(), 2u);
}

TEST(SweepCommand, TheHighlightLawMissesMoreOnCoarserMeshesAndTighterLobes) {
    TempDir dir("sweep");
    auto r = runCommand(binary + " sweep " + missedHighlight +
                        " --size 96x96 --shininess 20,400 --tessellation 3,24 --positions 2 --json " + dir.file("l.json"));
    ASSERT_EQ(r.exitCode, 0) << r.out << r.err;
    nlohmann::json rows = nlohmann::json::parse(readWholeFile(dir.file("l.json")))["rows"];
    ASSERT_EQ(rows.size(), 4u);
    // Rows: (20, 3), (20, 24), (400, 3), (400, 24). n Delta^2 = 5.5 for 400 on level
    // 3 (Delta = 2.4 alpha): highlights fall between vertices there, never at n = 20 on
    // level 24 (n Delta^2 = 0.086).
    EXPECT_EQ(rows[1]["missed"], 0);
    EXPECT_GT(rows[2]["missed_fraction"].get<double>(), rows[1]["missed_fraction"].get<double>());
    EXPECT_LT(rows[2]["peak_kept"].get<double>(), rows[1]["peak_kept"].get<double>());
    EXPECT_EQ(runCommand(binary + " sweep " + std::string(SHADECHECK_SOURCE_DIR) +
                         "/scenes/catalog/lecture/mytest3.scene --shininess 10")
                  .exitCode,
              4)
        << "the law needs a scene of one sphere";
}

}  // namespace
}  // namespace shadecheck::verify
