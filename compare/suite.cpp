// Gate aggregation over the cases of a run.
#include "compare/suite.h"

namespace shadecheck::compare {

SuiteCase SuiteCase::notRun(std::string suite, std::string name, std::string error) {
    SuiteCase c;
    c.suite = std::move(suite);
    c.name = std::move(name);
    c.error = std::move(error);
    return c;
}

const NamedComparison* SuiteCase::find(std::string_view comparison) const {
    for (const NamedComparison& c : comparisons) {
        if (c.name == comparison) return &c;
    }
    return nullptr;
}

Verdict SuiteCase::verdict() const {
    if (!error.empty()) return Verdict::error;
    Verdict verdict = Verdict::pass;
    for (const GateOutcome& gate : gates) verdict = worse(verdict, gate.verdict);
    return verdict;
}

void applyGates(SuiteCase& suiteCase, std::span<const Gate> gates) {
    for (const Gate& gate : gates) {
        if (const NamedComparison* comparison = suiteCase.find(gate.comparison)) {
            suiteCase.gates.push_back(evaluate(gate, comparison->result));
            continue;
        }
        std::string known;
        for (const NamedComparison& c : suiteCase.comparisons) known += (known.empty() ? "" : ", ") + c.name;
        std::string where = gate.origin.empty() ? "" : " (" + gate.origin + ")";
        suiteCase.gates.push_back({gate, std::nullopt, gate.onBreach,
                                   toString(gate) + ": this case has no comparison '" + gate.comparison +
                                       "', only " + known + where});
    }
}

Verdict SuiteReport::verdict() const {
    Verdict verdict = Verdict::pass;
    for (const SuiteCase& c : cases) verdict = worse(verdict, c.verdict());
    return verdict;
}

std::size_t SuiteReport::count(Verdict verdict) const {
    std::size_t n = 0;
    for (const SuiteCase& c : cases) n += c.verdict() == verdict;
    return n;
}

}  // namespace shadecheck::compare
