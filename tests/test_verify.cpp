// The verify library without the command: gates read from expect lines with compare's
// grammar (errors at the word), the comparisons gates resolve to, the budget gate, the
// effects the rasterizer shows, and a case's comparisons and gates on a small scene.
#include <cstdio>
#include <string>

#include <gtest/gtest.h>

#include "compare/compare.h"
#include "compare/metrics.h"
#include "raster/raster_renderer.h"
#include "scenes/parser.h"
#include "scenes/scene_error.h"
#include "shading/precision_budget.h"
#include "verify/gates.h"
#include "verify/mutation_matrix.h"
#include "verify/scene_reading.h"
#include "verify/verifier.h"

namespace {

using namespace shadecheck;

const std::string header =
    "size 64 48\ncamera 0 0 4 0 0 0 0 1 0 45\n"
    "directional 0 0 1 1 1 1\ndiffuse 0.5 0.5 0.5\nspecular 0.3 0.3 0.3\nshininess 20\n"
    "vertex -1 -1 0\nvertex 1 -1 0\nvertex 1 1 0\nvertex -1 1 0\ntri 0 1 2\ntri 0 2 3\n";  // a quad: two big triangles

scenes::Scene parse(const std::string& text) { return scenes::parseSceneText(text, "t.scene", "."); }

TEST(VerifyGates, ExpectLinesReadWithCompareGrammar) {
    const scenes::Scene scene = parse(header +
                                      "expect gouraud missed_highlight.count >= 1\n"
                                      "expect phong model.interior.max <= 1e-4\n"
                                      "expect phong interior.max < 2e-5\n");
    const std::vector<compare::Gate> phong = verify::expectedGates(scene, scenes::ShadingMode::phong);
    ASSERT_EQ(phong.size(), 2u);
    EXPECT_EQ(phong[0].comparison, "model");
    EXPECT_EQ(phong[0].metric, "interior.max");
    EXPECT_EQ(phong[0].op, compare::GateOp::lessEqual);
    EXPECT_EQ(phong[0].value, 1e-4);
    EXPECT_EQ(phong[0].origin, "t.scene:14:1");
    EXPECT_EQ(phong[1].comparison, "implementation");  // error statistics default to the implementation
    EXPECT_EQ(phong[1].op, compare::GateOp::less);
    const std::vector<compare::Gate> gouraud = verify::expectedGates(scene, scenes::ShadingMode::gouraud);
    ASSERT_EQ(gouraud.size(), 1u);
    EXPECT_EQ(gouraud[0].comparison, "model");  // detectors default to the model comparison
    EXPECT_TRUE(verify::expectedGates(scene, scenes::ShadingMode::flat).empty());
}

TEST(VerifyGates, TheBoundIsTheNumberWrittenNotItsFloat) {
    // The gate compares doubles: a measured 1e-4 must pass `<= 1e-4`, and a PSNR of
    // 40.099999 must fail `>= 40.1`. Rounding the bound through a float (1e-4 ->
    // 9.99999975e-05, 40.1 -> 40.0999985) breaks both.
    const scenes::Scene scene = parse(header + "expect phong interior.max <= 1e-4\nexpect phong overall.psnr >= 40.1\n");
    const std::vector<compare::Gate> gates = verify::expectedGates(scene, scenes::ShadingMode::phong);
    ASSERT_EQ(gates.size(), 2u);
    EXPECT_EQ(gates[0].value, 1e-4);
    EXPECT_TRUE(gates[0].holdsFor(1e-4));
    EXPECT_EQ(gates[1].value, 40.1);
    EXPECT_FALSE(gates[1].holdsFor(40.099999));
}

struct BadExpect {
    const char* name;
    std::string line;
    int column;
    std::vector<std::string> mentions;
};

class VerifyBadExpect : public ::testing::TestWithParam<BadExpect> {};

TEST_P(VerifyBadExpect, IsAnErrorAtItsWord) {
    const BadExpect& bad = GetParam();
    const scenes::Scene scene = parse(header + bad.line + "\n");  // the parser keeps the words as written
    try {
        verify::checkExpectations(scene);
        FAIL() << "no error for " << bad.line;
    } catch (const scenes::SceneError& error) {
        EXPECT_EQ(error.location.line, 13);  // the line after the header's twelve
        EXPECT_EQ(error.location.column, bad.column) << error.what();
        for (const std::string& word : bad.mentions) EXPECT_NE(std::string(error.what()).find(word), std::string::npos) << error.what();
    }
}

INSTANTIATE_TEST_SUITE_P(
    Words, VerifyBadExpect,
    ::testing::Values(BadExpect{"UnknownMetric", "expect phong no_such.metric <= 1", 14, {"metric", "'no_such.metric'"}},
                      BadExpect{"BadOperator", "expect phong interior.max =< 1", 27, {"'=<'", "<="}},
                      BadExpect{"BoundNotANumber", "expect phong interior.max <= x1", 30, {"'x1'", "finite"}},
                      BadExpect{"UnknownComparison", "expect phong shading.interior.max <= 1", 14, {"'shading'", "model"}}),
    [](const auto& info) { return std::string(info.param.name); });

TEST(VerifyGates, CommandLineGatesNameAComparisonVerifyHas) {
    EXPECT_EQ(verify::parseCommandLineGate("faceting.count==0", compare::Verdict::fail, "--gate").comparison, "model");
    EXPECT_EQ(verify::parseCommandLineGate("effects.overall.max<1", compare::Verdict::warn, "--warn-gate").comparison,
              "effects");
    EXPECT_THROW(verify::parseCommandLineGate("other.overall.max<1", compare::Verdict::fail, "--gate"), compare::GateError);
}

TEST(VerifyGates, BudgetGateQuotesTheFormulaItEvaluates) {
    const scenes::Scene scene = parse(header);
    const compare::Gate gate = verify::budgetGate(scene);
    // The gate holds the part every pixel gets; the specular part is compare's allowance.
    EXPECT_EQ(gate.value, shading::implementationBudgetFloor(scene.lightingScale()));
    EXPECT_EQ(shading::specularRelativeBudget(20.0), 20.0 * shading::budgetPerShininess);
    // The quoted text and the constants are one formula.
    const std::string formula = shading::implementationErrorBudgetFormula;
    double floor = 0.0, perShininess = 0.0;
    ASSERT_EQ(std::sscanf(formula.c_str(), "budget %lf max(A, 1) + %lf s S", &floor, &perShininess), 2) << formula;
    EXPECT_EQ(floor, shading::budgetFloor);
    EXPECT_EQ(perShininess, shading::budgetPerShininess);
    EXPECT_EQ(gate.origin.rfind(formula, 0), 0u) << gate.origin;
}

// The implementation comparison allows each pixel 5e-7 s of its own specular term: a
// case's result says so, and a scene of shininess 1e6 no longer gets a budget of 0.5 on
// every pixel (the diffuse-only floor is judged at 1e-5).
TEST(VerifyGates, TheSpecularShareIsThePixelsOwn) {
    const scenes::Scene scene = parse(header + "shininess 1e6\nsphere 0 0 0 1\n");
    verify::Verifier verifier;
    verify::VerifySettings settings;
    settings.modes = {scenes::ShadingMode::phong};
    std::optional<double> recomputed;
    const auto recompute = [&](const compare::SuiteCase&, const verify::CaseFrames& frames) {
        // From the frames: the excess with the allowance of 5e-7 s S.
        compare::CompareOptions options;
        options.specularRelativeError = shading::specularRelativeBudget(1e6);
        recomputed = compare::metricValue(compare::compare(frames.trace, frames.raster, options), "interior.excess");
    };
    const std::vector<compare::SuiteCase> cases = verifier.verify(scene, settings, recompute);
    ASSERT_EQ(cases.size(), 1u);
    EXPECT_EQ(cases[0].gates.at(0).gate.value, shading::budgetFloor);
    ASSERT_EQ(cases[0].comparisons.at(0).name, "implementation");
    ASSERT_TRUE(recomputed);
    EXPECT_EQ(compare::metricValue(cases[0].comparisons[0].result, "interior.excess"), recomputed);
}

TEST(VerifyEffects, TheRasterizerShowsAttenuationAndSpotsOnly) {
    constexpr scenes::Effects shown = raster::RasterRenderer::renderedEffects();
    EXPECT_TRUE(shown.attenuation);
    EXPECT_TRUE(shown.spotLights);
    EXPECT_FALSE(shown.shadows);
    EXPECT_FALSE(shown.reflection);
    EXPECT_EQ(scenes::Effects::all().without(shown), (scenes::Effects{.shadows = true, .reflection = true}));
    EXPECT_EQ(verify::VerifySettings{}.tracedEffects, shown);
}

TEST(Verifier, ACaseHasItsComparisonsAndGatesInOrder) {
    // hw3 calls for shadows, which the rasterizer cannot show: a third comparison.
    const scenes::Scene scene = parse(header + "expect phong interior.max <= 1\n");
    verify::VerifySettings settings;
    settings.modes = {scenes::ShadingMode::gouraud, scenes::ShadingMode::phong};
    settings.gates = {verify::parseCommandLineGate("overall.max <= 10", compare::Verdict::warn, "--warn-gate")};
    verify::Verifier verifier;
    std::vector<std::string> drawn;  // each case's frames are handed over as it is done
    const auto sink = [&drawn, &scene](const compare::SuiteCase& c, const verify::CaseFrames& frames) {
        EXPECT_EQ(frames.raster.width(), scene.width);
        EXPECT_EQ(frames.exact.width(), scene.width);
        drawn.push_back(c.name);
    };
    const std::vector<compare::SuiteCase> cases = verifier.verify(scene, settings, sink);
    ASSERT_EQ(cases.size(), 2u);
    EXPECT_EQ(drawn, (std::vector<std::string>{"gouraud", "phong"}));
    for (const compare::SuiteCase& c : cases) {
        ASSERT_EQ(c.comparisons.size(), 3u);
        EXPECT_EQ(c.comparisons[0].name, "implementation");
        EXPECT_EQ(c.comparisons[1].name, "model");
        EXPECT_EQ(c.comparisons[2].name, "effects");
        EXPECT_EQ(c.gates.front().gate.metric, "interior.excess");  // the budget first, on interior
        EXPECT_EQ(c.gates[1].gate.metric, "seam.excess");           // and on the continuous seams
        EXPECT_EQ(c.gates[2].gate.metric, "non_finite_values");
        EXPECT_EQ(c.gates.back().gate.origin, "--warn-gate");
        for (const compare::GateOutcome& gate : c.gates) EXPECT_EQ(gate.verdict, compare::Verdict::pass) << gate.text;
    }
    EXPECT_EQ(cases[0].gates.size(), 4u);  // gouraud: no expect line of its own
    EXPECT_EQ(cases[1].gates.size(), 5u);
    // One mode's case alone is the same case as in the run of all modes.
    const verify::SceneReferences references = verify::traceReferences(scene, settings);
    const compare::SuiteCase phong = verifier.verifyMode(scene, references, 1, settings);
    EXPECT_EQ(phong.name, "phong");
    EXPECT_EQ(compare::metricValue(phong.comparisons[0].result, "interior.max"),
              compare::metricValue(cases[1].comparisons[0].result, "interior.max"));
}

TEST(Verifier, AnEmptyClassWarnsInTheBuiltInGateAndFailsAUsersGate) {
    // The camera looks away from the quad: nothing is covered, nothing can be judged.
    std::string away = header;
    away.replace(away.find("camera 0 0 4 0 0 0"), 18, "camera 0 0 4 0 0 9");
    const scenes::Scene empty = parse(away);
    verify::VerifySettings settings;
    settings.modes = {scenes::ShadingMode::phong};
    verify::Verifier verifier;
    compare::SuiteCase c = verifier.verify(empty, settings).front();
    EXPECT_EQ(c.gates[0].verdict, compare::Verdict::warn) << c.gates[0].text;
    EXPECT_NE(c.gates[0].text.find("cannot be measured"), std::string::npos) << c.gates[0].text;
    EXPECT_EQ(c.gates[1].verdict, compare::Verdict::pass) << c.gates[1].text;  // no seam: nothing to judge
    EXPECT_EQ(c.verdict(), compare::Verdict::warn);
    const scenes::Scene gated = parse(away + "expect phong interior.max <= 1\n");
    c = verifier.verify(gated, settings).front();
    EXPECT_EQ(c.gates.back().verdict, compare::Verdict::fail) << c.gates.back().text;
}

TEST(MutationMatrix, AMutantThatCannotChangeTheSceneIsEquivalentThereAndNotCounted) {
    // No spot light in the scene: reversing the spot direction changes no pixel.
    const scenes::Scene scene = parse(header);
    const auto mutants = verify::selectMutants({"spot-direction-reversed", "eye-vector-reversed"});
    const verify::KillMatrix matrix = verify::runKillMatrix({verify::SceneInput{"t.scene", scene, ""}}, {"quad"}, mutants);
    ASSERT_TRUE(matrix.falseAlarms.empty()) << matrix.falseAlarms.front();
    ASSERT_EQ(matrix.rows.size(), 2u);
    EXPECT_TRUE(matrix.rows[0].equivalent());
    EXPECT_FALSE(matrix.rows[0].killed());
    EXPECT_EQ(matrix.rows[0].cells[0].largestChange, 0.0);
    EXPECT_TRUE(matrix.rows[1].killed()) << verify::formatKillMatrix(matrix);
    EXPECT_FALSE(matrix.rows[1].cells[0].equivalent);
    EXPECT_EQ(matrix.live(), 1u);
    EXPECT_TRUE(matrix.complete());
    EXPECT_NE(verify::formatKillMatrix(matrix).find("1/1 live mutants killed"), std::string::npos)
        << verify::formatKillMatrix(matrix);
}

}  // namespace
