#include "verify/gates.h"

#include <algorithm>

#include "compare/finite_check.h"
#include "compare/metrics.h"
#include "compare/number_format.h"
#include "scenes/lexer.h"
#include "scenes/scene_error.h"
#include "shading/precision_budget.h"

namespace shadecheck::verify {

namespace {

constexpr std::string_view comparisons[] = {"implementation", "model", "effects"};

bool isComparison(std::string_view name) {
    return std::find(std::begin(comparisons), std::end(comparisons), name) != std::end(comparisons);
}

std::string comparisonList() {
    std::string list;
    for (std::string_view name : comparisons) list += (list.empty() ? "" : ", ") + std::string(name);
    return list;
}

// compare's gate grammar applied to one word of the line; its message, at the word.
template <typename Parse>
auto parseWord(const scenes::LocatedWord& word, Parse parse) {
    try {
        return parse(word.text);
    } catch (const compare::GateError& error) {
        throw scenes::SceneError(word.location, std::string("'expect': ") + error.what());
    }
}

}  // namespace

std::span<const std::string_view> comparisonNames() { return comparisons; }

compare::Gate resolveComparison(compare::Gate gate) {
    if (gate.comparison.empty()) {
        gate.comparison = compare::isDetectorMetric(gate.metric) ? "model"
                          : compare::isEffectMetric(gate.metric) ? "effects"
                                                                 : "implementation";
    }
    return gate;
}

compare::Gate parseCommandLineGate(std::string_view text, compare::Verdict onBreach, const std::string& origin) {
    compare::Gate gate = resolveComparison(compare::parseGate(text, onBreach, origin));
    if (!isComparison(gate.comparison)) {
        throw compare::GateError("'" + std::string(text) + "': verify has no comparison '" + gate.comparison +
                                 "'; it has " + comparisonList());
    }
    return gate;
}

std::vector<compare::Gate> expectedGates(const scenes::Scene& scene, scenes::ShadingMode mode) {
    std::vector<compare::Gate> gates;
    for (const scenes::Expectation& e : scene.expectations) {
        const compare::GateMetric metric = parseWord(e.metric, compare::parseGateMetric);
        if (!metric.comparison.empty() && !isComparison(metric.comparison)) {
            throw scenes::SceneError(e.metric.location, "'expect': no comparison '" + metric.comparison + "' in " +
                                                            scenes::quoted(e.metric.text) + "; verify has " +
                                                            comparisonList());
        }
        compare::Gate gate;
        gate.comparison = metric.comparison;
        gate.metric = metric.metric;
        gate.op = parseWord(e.op, compare::parseGateOpWord);
        gate.value = parseWord(e.bound, compare::parseGateBound);
        gate.origin = e.location.toString();
        if (e.mode == mode) gates.push_back(resolveComparison(gate));
    }
    return gates;
}

compare::Gate budgetGate(const scenes::Scene& scene) {
    compare::Gate gate;
    gate.comparison = "implementation";
    gate.metric = "interior.excess";
    gate.op = compare::GateOp::lessEqual;
    // The part of the budget every pixel gets; the part relative to each pixel's specular
    // term is compare's allowance (implementationCompareOptions).
    gate.value = shading::implementationBudgetFloor(scene.lightingScale());
    // No pixel shows the same triangle in both frames (nothing covered, or triangles
    // smaller than the pixels everywhere): nothing to hold to the budget, said as a warning.
    gate.onUnmeasured = compare::Verdict::warn;
    gate.origin = std::string(shading::implementationErrorBudgetFormula) +
                  " with s = " + compare::formatNumber(scene.maxShininess()) +
                  ", A = " + compare::formatNumber(scene.lightingScale()) + ": docs/PRECISION.md";
    return gate;
}

compare::Gate seamGate(const scenes::Scene& scene) {
    compare::Gate gate = budgetGate(scene);
    gate.metric = "seam.excess";
    gate.onUnmeasured = compare::Verdict::pass;
    return gate;
}

compare::GateOutcome finiteFramesOutcome(std::initializer_list<std::pair<const char*, const image::Frame*>> frames) {
    std::vector<NonFiniteFinding> findings;
    for (const auto& [name, frame] : frames) {
        if (frame) findings.emplace_back(name, compare::findNonFinite(*frame));
    }
    return finiteFramesOutcome(findings);
}

compare::GateOutcome finiteFramesOutcome(const std::vector<NonFiniteFinding>& findings) {
    compare::GateOutcome outcome;
    outcome.gate.metric = "non_finite_values";
    outcome.gate.op = compare::GateOp::equal;
    outcome.gate.value = 0.0;
    outcome.gate.origin = "built in";
    double total = 0.0;
    std::string first;
    for (const auto& [name, found] : findings) {
        if (found) {
            total += static_cast<double>(found->values);
            if (first.empty()) {
                first = name + " " + found->channel + " = " + compare::formatNumber(found->value) + " at (" +
                        std::to_string(found->x) + ", " + std::to_string(found->y) + ")";
            }
        }
    }
    outcome.measured = total;
    outcome.verdict = total == 0.0 ? compare::Verdict::pass : compare::Verdict::fail;
    outcome.text = "no NaN or Inf in any layer of any frame: ";
    outcome.text += total == 0.0 ? "none" : compare::formatNumber(total) + " values, the first " + first;
    return outcome;
}

}  // namespace shadecheck::verify
