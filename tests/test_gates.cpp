// Tests of gates (compare/gate.h), their aggregation over a run (compare/suite.h) and
// the run's reports (report/suite_report.h: text, JSON, JUnit XML).
#include <unistd.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <limits>
#include <optional>
#include <string>
#include <utility>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "compare/compare.h"
#include "compare/finite_check.h"
#include "compare/gate.h"
#include "compare/suite.h"
#include "image/aov.h"
#include "image/image_error.h"
#include "report/suite_report.h"

namespace shadecheck::compare {
namespace {

using namespace shadecheck::report;  // the writers of the results under test

using image::Frame;

// 8x8 render frames, one object, one triangle, so every pixel away from the border is
// interior; the test differs from the reference by `error` on R of pixel (4, 4).
struct Pair {
    Frame reference = image::aov::makeRenderFrame(8, 8);
    Frame test = image::aov::makeRenderFrame(8, 8);
};

Pair pairWithError(float error) {
    Pair p;
    for (Frame* f : {&p.reference, &p.test}) {
        for (float& a : f->channel("A")) a = 1.0f;
        for (float& id : f->channel("objectID")) id = 0.0f;
        for (float& id : f->channel("primID")) id = 0.0f;
        for (float& r : f->channel("R")) r = 0.5f;
    }
    p.test.channel("R")[4 * 8 + 4] += error;
    return p;
}

Result resultWithError(float error) {
    Pair p = pairWithError(error);
    return compare(p.reference, p.test);
}

TEST(Gates, ParseTheCommandLineForm) {
    Gate g = parseGate("interior.max<=1e-3");
    EXPECT_EQ(g.comparison, "");
    EXPECT_EQ(g.metric, "interior.max");
    EXPECT_EQ(g.op, GateOp::lessEqual);
    EXPECT_EQ(g.value, 1e-3);
    EXPECT_EQ(g.onBreach, Verdict::fail);
    EXPECT_EQ(g.origin, "--gate");

    Gate spaced = parseGate(" model.missed_highlight.count >= 1 ", Verdict::warn, "here");
    EXPECT_EQ(spaced.comparison, "model");
    EXPECT_EQ(spaced.metric, "missed_highlight.count");
    EXPECT_EQ(spaced.op, GateOp::greaterEqual);
    EXPECT_EQ(spaced.value, 1.0);
    EXPECT_EQ(spaced.onBreach, Verdict::warn);
    EXPECT_EQ(spaced.origin, "here");
    EXPECT_EQ(toString(spaced), "model.missed_highlight.count >= 1");

    EXPECT_EQ(parseGate("faceting.count==0").op, GateOp::equal);
    EXPECT_EQ(parseGate("edge.p99<2").op, GateOp::less);
    EXPECT_EQ(parseGate("overall.psnr>40").op, GateOp::greater);
    // A class name is never taken for a comparison prefix.
    EXPECT_EQ(parseGate("interior.specular.max<=1").comparison, "");
    EXPECT_EQ(parseGate("interior.specular.max<=1").metric, "interior.specular.max");
}

TEST(Gates, MalformedGatesSayWhatWasExpected) {
    auto message = [](std::string_view text) {
        try {
            parseGate(text);
        } catch (const GateError& e) {
            return std::string(e.what());
        }
        return std::string("no error");
    };
    EXPECT_NE(message("interior.maximum<=1").find("unknown gate metric 'interior.maximum'"), std::string::npos);
    EXPECT_NE(message("interior.max").find("expected METRIC OP VALUE"), std::string::npos);
    EXPECT_NE(message("interior.max=<1").find("'=<' is not a comparison"), std::string::npos);
    EXPECT_NE(message("interior.max<=").find("is not a finite number"), std::string::npos);
    EXPECT_NE(message("interior.max<=nan").find("is not a finite number"), std::string::npos);
    EXPECT_NE(message("interior.max<=inf").find("is not a finite number"), std::string::npos);
    EXPECT_NE(message("interior.max<=1e-3x").find("is not a finite number"), std::string::npos);
    EXPECT_NE(message("interior.nosuch.max<=1").find("unknown gate metric"), std::string::npos);
    // Any word may name a comparison: which exist is the caller's business (suite.h).
    EXPECT_EQ(parseGate("nosuch.interior.max<=1").comparison, "nosuch");
}

TEST(Gates, EvaluateAgainstTheMeasuredValue) {
    Result r = resultWithError(0.25f);
    GateOutcome breached = evaluate(parseGate("interior.max<=0.1", Verdict::fail, "scene.test:3:1"), r);
    ASSERT_TRUE(breached.measured);
    EXPECT_EQ(*breached.measured, 0.25);
    EXPECT_EQ(breached.verdict, Verdict::fail);
    EXPECT_NE(breached.text.find("measured 0.25 (scene.test:3:1)"), std::string::npos) << breached.text;

    EXPECT_EQ(evaluate(parseGate("interior.max<=0.25"), r).verdict, Verdict::pass);
    EXPECT_EQ(evaluate(parseGate("interior.max<0.25"), r).verdict, Verdict::fail);
    EXPECT_EQ(evaluate(parseGate("interior.max<0.1", Verdict::warn), r).verdict, Verdict::warn);
    EXPECT_EQ(evaluate(parseGate("overall.max>0.2"), r).verdict, Verdict::pass);
    EXPECT_EQ(evaluate(parseGate("interior.pixels==64"), r).verdict, Verdict::pass)
        << "one triangle covers the frame: every pixel is interior";
}

TEST(Gates, AFigureThatCannotBeComputedBreachesTheGate) {
    // Frames without id layers have no classes: interior.max does not exist.
    Frame a(4, 4), b(4, 4);
    for (Frame* f : {&a, &b}) {
        for (const char* c : {"R", "G", "B"}) f->addChannel(c, 0.5f);
    }
    Result r = compare(a, b);
    GateOutcome outcome = evaluate(parseGate("interior.max<=1"), r);
    EXPECT_FALSE(outcome.measured);
    EXPECT_EQ(outcome.verdict, Verdict::fail);
    EXPECT_NE(outcome.text.find("cannot be measured"), std::string::npos);
    EXPECT_EQ(evaluate(parseGate("overall.max<=1"), r).verdict, Verdict::pass);
}

TEST(Gates, NaNNeverSatisfiesAGate) {
    Gate g = parseGate("interior.max<=1");
    EXPECT_FALSE(g.holdsFor(std::numeric_limits<double>::quiet_NaN()));
    EXPECT_TRUE(parseGate("overall.psnr>=40").holdsFor(std::numeric_limits<double>::infinity()));
}

SuiteCase caseWith(const std::string& suite, const std::string& name, float error) {
    SuiteCase c;
    c.suite = suite;
    c.name = name;
    c.comparisons.push_back({"implementation", "trace phong", "raster phong", resultWithError(error)});
    c.timingsMs = {{"raster", 250.0}, {"trace", 250.0}};
    return c;
}

TEST(Suite, GatesPickTheirComparisonAndAggregate) {
    SuiteCase c = caseWith("a.scene", "phong", 0.25f);
    c.comparisons.push_back({"model", "trace exact", "raster phong", resultWithError(0.0f)});
    Gate onModel = parseGate("model.interior.max<=0.1");
    Gate onImplementation = parseGate("implementation.interior.max<=0.1", Verdict::warn);
    applyGates(c, std::vector<Gate>{onModel, onImplementation});
    ASSERT_EQ(c.gates.size(), 2u);
    EXPECT_EQ(c.gates[0].verdict, Verdict::pass) << "the model comparison has no error";
    EXPECT_EQ(c.gates[1].verdict, Verdict::warn);
    EXPECT_EQ(c.verdict(), Verdict::warn);

    SuiteReport report;
    report.cases.push_back(c);
    EXPECT_EQ(report.verdict(), Verdict::warn);
    SuiteCase failing = caseWith("a.scene", "gouraud", 0.25f);
    applyGates(failing, std::vector<Gate>{parseGate("implementation.interior.max<=0.1")});
    report.cases.push_back(failing);
    EXPECT_EQ(report.verdict(), Verdict::fail);
    EXPECT_EQ(exitCode(report.verdict()), 2);
    EXPECT_EQ(SuiteReport{}.verdict(), Verdict::pass);
}

TEST(Suite, AGateOnAComparisonTheCaseLacksIsBreached) {
    SuiteCase c = caseWith("a.scene", "phong", 0.0f);
    applyGates(c, std::vector<Gate>{parseGate("effects.overall.max<=1"), parseGate("interior.max<=1", Verdict::warn)});
    ASSERT_EQ(c.gates.size(), 2u);
    EXPECT_FALSE(c.gates[0].measured);
    EXPECT_EQ(c.gates[0].verdict, Verdict::fail);
    EXPECT_NE(c.gates[0].text.find("no comparison 'effects', only implementation"), std::string::npos)
        << c.gates[0].text;
    EXPECT_EQ(c.gates[1].verdict, Verdict::warn) << "an unresolved (empty) comparison";
}

SuiteReport sampleReport() {
    SuiteReport report;
    SuiteCase passing = caseWith("scenes/a&b.scene", "phong", 0.0f);
    applyGates(passing, std::vector<Gate>{parseGate("implementation.interior.max<=0.1")});
    SuiteCase failing = caseWith("scenes/a&b.scene", "gouraud", 0.25f);
    applyGates(failing, std::vector<Gate>{parseGate("implementation.interior.max<=0.1", Verdict::fail, "x.scene:2:1"),
                                          parseGate("implementation.interior.max<=0.2", Verdict::warn)});
    failing.notes.push_back("left out: shadows <&>");
    SuiteCase other = caseWith("scenes/c.scene", "flat", 0.0f);
    report.cases = {passing, failing, other};
    return report;
}

TEST(SuiteReport, TextLeadsEachCaseWithItsVerdictAndEndsWithTheRuns) {
    std::string text = formatSuiteText(sampleReport());
    EXPECT_NE(text.find("PASS  scenes/a&b.scene [phong]"), std::string::npos) << text;
    EXPECT_NE(text.find("FAIL  scenes/a&b.scene [gouraud]"), std::string::npos) << text;
    EXPECT_NE(text.find("interior 64 px, max 0.25 @ (4, 4)"), std::string::npos) << text;
    EXPECT_NE(text.find("FAIL implementation.interior.max <= 0.1: measured 0.25 (x.scene:2:1)"), std::string::npos)
        << text;
    EXPECT_NE(text.find("WARN implementation.interior.max <= 0.2"), std::string::npos) << text;
    EXPECT_NE(text.find("note: left out: shadows <&>"), std::string::npos) << text;
    EXPECT_TRUE(text.ends_with("FAIL: 3 cases, 2 passed, 0 warned, 1 failed\n")) << text;
}

TEST(SuiteReport, JsonHasEveryCaseGateAndTiming) {
    nlohmann::json j = toJson(sampleReport());
    EXPECT_EQ(j["schema"], "shadecheck.verify");
    EXPECT_EQ(j["version"], 1);
    EXPECT_EQ(j["verdict"], "fail");
    ASSERT_EQ(j["cases"].size(), 3u);
    const nlohmann::json& failing = j["cases"][1];
    EXPECT_EQ(failing["suite"], "scenes/a&b.scene");
    EXPECT_EQ(failing["name"], "gouraud");
    EXPECT_EQ(failing["verdict"], "fail");
    EXPECT_EQ(failing["timings_ms"]["raster"], 250.0);
    ASSERT_EQ(failing["gates"].size(), 2u);
    EXPECT_EQ(failing["gates"][0]["metric"], "interior.max");
    EXPECT_EQ(failing["gates"][0]["comparison"], "implementation");
    EXPECT_EQ(failing["gates"][0]["op"], "<=");
    EXPECT_EQ(failing["gates"][0]["measured"], 0.25);
    EXPECT_EQ(failing["gates"][0]["verdict"], "fail");
    EXPECT_EQ(failing["gates"][0]["origin"], "x.scene:2:1");
    EXPECT_EQ(failing["gates"][1]["on_breach"], "warn");
    const nlohmann::json& implementation = failing["comparisons"]["implementation"];
    EXPECT_EQ(implementation["reference"], "trace phong");
    EXPECT_EQ(implementation["result"]["schema"], "shadecheck.compare");
    EXPECT_EQ(implementation["result"]["classes"]["interior"]["max"]["error"], 0.25);
}

// The number of non-overlapping occurrences of needle.
std::size_t count(const std::string& text, std::string_view needle) {
    std::size_t n = 0;
    for (std::size_t at = text.find(needle); at != std::string::npos; at = text.find(needle, at + needle.size())) ++n;
    return n;
}

TEST(SuiteReport, JunitHasASuitePerSceneAndACasePerMode) {
    std::string xml = toJunitXml(sampleReport());
    EXPECT_TRUE(xml.starts_with("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<testsuites ")) << xml;
    EXPECT_NE(xml.find("<testsuites name=\"shadecheck verify\" tests=\"3\" failures=\"1\" errors=\"0\" time=\"1.500\">"),
              std::string::npos)
        << xml;
    EXPECT_NE(xml.find("<testsuite name=\"scenes/a&amp;b.scene\" tests=\"2\" failures=\"1\""), std::string::npos) << xml;
    EXPECT_NE(xml.find("<testsuite name=\"scenes/c.scene\" tests=\"1\" failures=\"0\""), std::string::npos) << xml;
    EXPECT_NE(xml.find("<testcase classname=\"scenes/a&amp;b.scene\" name=\"gouraud\" time=\"0.500\">"),
              std::string::npos)
        << xml;
    EXPECT_EQ(count(xml, "<testcase "), 3u);
    EXPECT_EQ(count(xml, "</testcase>"), 3u);
    EXPECT_EQ(count(xml, "<failure "), 1u);
    EXPECT_NE(xml.find("<failure type=\"gate\" message=\"1 gate failed\">implementation.interior.max &lt;= 0.1: "
                       "measured 0.25 (x.scene:2:1)\n</failure>"),
              std::string::npos)
        << xml;
    EXPECT_NE(xml.find("WARNING: implementation.interior.max &lt;= 0.2"), std::string::npos) << xml;
    EXPECT_NE(xml.find("note: left out: shadows &lt;&amp;&gt;"), std::string::npos) << xml;
    EXPECT_EQ(xml.find("<&>"), std::string::npos) << "markup characters are escaped";
}

// A run with a case of each verdict: warned (a warn gate only), failed, not run.
SuiteReport everyVerdict() {
    SuiteReport report;
    SuiteCase warned = caseWith("scenes/w.scene", "phong", 0.25f);
    applyGates(warned, std::vector<Gate>{parseGate("implementation.interior.max<=0.2", Verdict::warn, "--warn-gate")});
    SuiteCase passed = caseWith("scenes/w.scene", "flat", 0.0f);
    report.cases = {warned, passed, SuiteCase::notRun("bad.scene", "flat", "bad.scene:2:14: 'sphere' takes 4 numbers")};
    return report;
}

TEST(SuiteReport, ACaseNotRunIsAnErrorThatOutranksEveryOtherVerdict) {
    const SuiteReport report = everyVerdict();
    EXPECT_EQ(report.cases[2].verdict(), Verdict::error);
    EXPECT_EQ(report.verdict(), Verdict::error);
    EXPECT_EQ(exitCode(Verdict::error), 4) << "an input error, as a bad scene alone";
    EXPECT_EQ(worse(Verdict::fail, Verdict::error), Verdict::error);
    EXPECT_EQ(report.count(Verdict::warn), 1u);
    EXPECT_EQ(report.count(Verdict::error), 1u);

    const std::string text = formatSuiteText(report);
    EXPECT_NE(text.find("ERROR  bad.scene [flat]\n  not run: bad.scene:2:14: 'sphere' takes 4 numbers\n"),
              std::string::npos)
        << text;
    EXPECT_TRUE(text.ends_with("ERROR: 3 cases, 1 passed, 1 warned, 0 failed, 1 not run (input error)\n")) << text;

    const nlohmann::json j = toJson(report);
    EXPECT_EQ(j["verdict"], "error");
    EXPECT_EQ(j["cases"][2]["verdict"], "error");
    EXPECT_EQ(j["cases"][2]["error"], "bad.scene:2:14: 'sphere' takes 4 numbers");
    EXPECT_TRUE(j["cases"][0]["error"].is_null());
    EXPECT_TRUE(j["cases"][2]["comparisons"].empty());
}

TEST(SuiteReport, JunitErrorsAndWarnings) {
    const std::string xml = toJunitXml(everyVerdict());
    EXPECT_NE(xml.find("<testsuites name=\"shadecheck verify\" tests=\"3\" failures=\"0\" errors=\"1\""),
              std::string::npos)
        << xml;
    EXPECT_NE(xml.find("<testsuite name=\"bad.scene\" tests=\"1\" failures=\"0\" errors=\"1\""), std::string::npos)
        << xml;
    EXPECT_NE(xml.find("<testcase classname=\"bad.scene\" name=\"flat\" time=\"0.000\">\n      <error type=\"input\" "
                       "message=\"bad.scene:2:14: &apos;sphere&apos; takes 4 numbers\">"),
              std::string::npos)
        << xml;
    // The warned case passes (no failure) and says why, first in its output and in its
    // suite's properties, which come before the suite's test cases.
    EXPECT_EQ(count(xml, "<failure"), 0u) << xml;
    EXPECT_NE(xml.find("<testsuite name=\"scenes/w.scene\" tests=\"2\" failures=\"0\" errors=\"0\" skipped=\"0\" "
                       "time=\"1.000\">\n    <properties>\n      <property name=\"shadecheck.warning.phong\" "
                       "value=\"implementation.interior.max &lt;= 0.2: measured 0.25 (--warn-gate)\"/>\n    "
                       "</properties>\n    <testcase "),
              std::string::npos)
        << xml;
    EXPECT_NE(xml.find("name=\"phong\" time=\"0.500\">\n      <system-out>WARNING: implementation.interior.max &lt;= 0.2"),
              std::string::npos)
        << xml;
    EXPECT_EQ(count(xml, "<property "), 1u) << "only the warned case: " << xml;
}

TEST(SuiteReport, JunitNamesSuitesRelativeToTheRoot) {
    namespace fs = std::filesystem;
    const fs::path root = fs::temp_directory_path() / ("shadecheck-test-root-" + std::to_string(::getpid()));
    fs::create_directories(root / "catalog" / "a");
    EXPECT_EQ(junitSuiteName((root / "catalog/a/x.scene").string(), root), "catalog/a/x.scene");
    EXPECT_EQ(junitSuiteName((root / "catalog/a/../a/x.scene").string(), root / "catalog"), "a/x.scene");
    EXPECT_EQ(junitSuiteName((root / "y.scene").string(), root / "catalog"), "../y.scene");
    // Through a link to a folder, as getcwd() would resolve it.
    fs::create_directory_symlink(root / "catalog", root / "link");
    EXPECT_EQ(junitSuiteName((root / "link/a/x.scene").string(), root / "catalog"), "a/x.scene");
    EXPECT_EQ(junitSuiteName("scenes/c.scene", ""), "scenes/c.scene") << "no root: as given";
    const std::string xml = toJunitXml(everyVerdict(), {fs::current_path() / "scenes"});
    EXPECT_NE(xml.find("<testcase classname=\"w.scene\""), std::string::npos) << xml;
    EXPECT_NE(xml.find("<testcase classname=\"../bad.scene\""), std::string::npos) << xml;
    fs::remove_all(root);
}

TEST(SuiteReport, WritesAreAtomicAndNameThePath) {
    const std::filesystem::path dir = std::filesystem::temp_directory_path() / "shadecheck-test-gates";
    std::filesystem::create_directories(dir);
    writeJunit(sampleReport(), dir / "r.xml");
    writeSuiteJson(sampleReport(), dir / "r.json");
    std::ifstream json(dir / "r.json");
    EXPECT_EQ(nlohmann::json::parse(json)["cases"].size(), 3u);
    try {
        writeJunit(sampleReport(), dir / "missing" / "r.xml");
        FAIL() << "wrote into a missing folder";
    } catch (const image::FileError& e) {
        EXPECT_NE(std::string(e.what()).find("missing/r.xml"), std::string::npos) << e.what();
    }
    EXPECT_FALSE(std::filesystem::exists(dir / "missing"));
    std::filesystem::remove_all(dir);
}

TEST(FiniteCheck, FindsTheFirstNonFiniteValueInAnyLayer) {
    Frame f = image::aov::makeRenderFrame(4, 3);
    EXPECT_FALSE(findNonFinite(f));
    f.channel("N.Y")[2 * 4 + 1] = std::numeric_limits<float>::infinity();
    f.channel("N.Y")[2 * 4 + 3] = std::numeric_limits<float>::quiet_NaN();
    f.channel("Z")[0] = std::numeric_limits<float>::quiet_NaN();
    auto found = findNonFinite(f);
    ASSERT_TRUE(found);
    EXPECT_EQ(found->values, 3u);
    // Channels in the frame's order: N comes before Z in image/aov.h's list.
    EXPECT_EQ(found->channel, "N.Y");
    EXPECT_EQ(found->x, 1);
    EXPECT_EQ(found->y, 2);
    EXPECT_TRUE(std::isinf(found->value));
}

// On a frame whose channels are longer than a vector's lanes, values of every kind (NaN
// of both signs and payloads, infinities, the largest float, denormals) at odd places:
// the count and the first of a value-by-value scan with std::isfinite.
TEST(FiniteCheck, CountsAndFindsWhatAScanOfEveryValueFinds) {
    Frame f = image::aov::makeRenderFrame(37, 11);
    const float specials[] = {std::numeric_limits<float>::quiet_NaN(), -std::numeric_limits<float>::quiet_NaN(),
                              std::numeric_limits<float>::signaling_NaN(), std::numeric_limits<float>::infinity(),
                              -std::numeric_limits<float>::infinity(), std::numeric_limits<float>::max(),
                              -std::numeric_limits<float>::max(), std::numeric_limits<float>::denorm_min(), -0.0f};
    std::uint32_t state = 5;
    for (const std::string& name : f.channelNames()) {
        for (float& v : f.channel(name)) {
            state = state * 1664525u + 1013904223u;
            v = (state >> 8) % 29 == 0 ? specials[(state >> 16) % std::size(specials)] : 0.5f;
        }
    }
    std::size_t values = 0;
    std::optional<std::pair<std::string, std::size_t>> first;
    for (const std::string& name : f.channelNames()) {
        const std::span<const float> c = f.channel(name);
        for (std::size_t i = 0; i < c.size(); ++i) {
            if (std::isfinite(c[i])) continue;
            ++values;
            if (!first) first = std::pair{name, i};
        }
    }
    ASSERT_TRUE(first);
    const auto found = findNonFinite(f);
    ASSERT_TRUE(found);
    EXPECT_EQ(found->values, values);
    EXPECT_EQ(found->channel, first->first);
    EXPECT_EQ(found->x, static_cast<int>(first->second % 37));
    EXPECT_EQ(found->y, static_cast<int>(first->second / 37));
    EXPECT_EQ(std::bit_cast<std::uint32_t>(found->value), std::bit_cast<std::uint32_t>(f.channel(first->first)[first->second]));
}

}  // namespace
}  // namespace shadecheck::compare
