// Gate syntax and evaluation.
#include "compare/gate.h"

#include <cctype>
#include <charconv>
#include <cmath>

#include "compare/metrics.h"
#include "compare/number_format.h"

namespace shadecheck::compare {

namespace {

std::string_view trim(std::string_view text) {
    while (!text.empty() && std::isspace(static_cast<unsigned char>(text.front()))) text.remove_prefix(1);
    while (!text.empty() && std::isspace(static_cast<unsigned char>(text.back()))) text.remove_suffix(1);
    return text;
}

bool isWord(std::string_view text) {
    if (text.empty()) return false;
    for (char c : text) {
        if (!std::islower(static_cast<unsigned char>(c)) && c != '_') return false;
    }
    return true;
}

bool isClassName(std::string_view word) {
    for (std::string_view name : metricNames()) {
        if (name.substr(0, name.find('.')) == word) return true;
    }
    return false;
}

}  // namespace

std::string_view toString(GateOp op) {
    switch (op) {
    case GateOp::less: return "<";
    case GateOp::lessEqual: return "<=";
    case GateOp::greater: return ">";
    case GateOp::greaterEqual: return ">=";
    case GateOp::equal: return "==";
    }
    return "?";
}

std::optional<GateOp> parseGateOp(std::string_view text) {
    for (GateOp op : {GateOp::less, GateOp::lessEqual, GateOp::greater, GateOp::greaterEqual, GateOp::equal}) {
        if (text == toString(op)) return op;
    }
    return std::nullopt;
}

bool Gate::holdsFor(double measured) const {
    switch (op) {
    case GateOp::less: return measured < value;
    case GateOp::lessEqual: return measured <= value;
    case GateOp::greater: return measured > value;
    case GateOp::greaterEqual: return measured >= value;
    case GateOp::equal: return measured == value;
    }
    return false;
}

std::string toString(const Gate& gate) {
    std::string text = gate.comparison.empty() ? "" : gate.comparison + ".";
    return text + gate.metric + " " + std::string(toString(gate.op)) + " " + formatNumber(gate.value);
}

std::ostream& operator<<(std::ostream& out, const Gate& gate) { return out << toString(gate); }

GateMetric parseGateMetric(std::string_view text) {
    GateMetric parsed;
    std::string_view metric = text;
    std::size_t dot = text.find('.');
    if (dot != std::string_view::npos && isWord(text.substr(0, dot)) && !isClassName(text.substr(0, dot))) {
        parsed.comparison = std::string(text.substr(0, dot));
        metric = text.substr(dot + 1);
    }
    if (!isMetricName(metric)) {
        throw GateError("unknown gate metric '" + std::string(text) +
                        "': expected [COMPARISON.]CLASS.METRIC, e.g. interior.max or model.missed_highlight.count "
                        "(the list: docs/scene-language.md, \"expect\")");
    }
    parsed.metric = std::string(metric);
    return parsed;
}

GateOp parseGateOpWord(std::string_view word) {
    std::optional<GateOp> op = parseGateOp(word);
    if (!op) throw GateError("'" + std::string(word) + "' is not a comparison; expected one of < <= > >= ==");
    return *op;
}

double parseGateBound(std::string_view word) {
    double value = 0.0;
    auto [end, error] = std::from_chars(word.data(), word.data() + word.size(), value);
    if (word.empty() || error != std::errc() || end != word.data() + word.size() || !std::isfinite(value)) {
        throw GateError("the bound '" + std::string(word) + "' is not a finite number");
    }
    return value;
}

Gate parseGate(std::string_view text, Verdict onBreach, std::string origin) {
    std::size_t opStart = text.find_first_of("<>=");
    if (opStart == std::string_view::npos) {
        throw GateError("gate '" + std::string(text) + "': expected METRIC OP VALUE with OP one of < <= > >= ==, e.g. interior.max<=1e-3");
    }
    std::size_t opEnd = text.find_first_not_of("<>=", opStart);
    if (opEnd == std::string_view::npos) opEnd = text.size();
    auto inGate = [&text](auto parse, std::string_view word) {
        try {
            return parse(word);
        } catch (const GateError& error) {
            throw GateError("gate '" + std::string(text) + "': " + error.what());
        }
    };
    GateOp op = inGate(parseGateOpWord, text.substr(opStart, opEnd - opStart));
    GateMetric metric = parseGateMetric(trim(text.substr(0, opStart)));
    double value = inGate(parseGateBound, trim(text.substr(opEnd)));
    return Gate{metric.comparison, metric.metric, op, value, onBreach, std::nullopt, std::move(origin)};
}

GateOutcome evaluate(const Gate& gate, const Result& result) {
    GateOutcome outcome{gate, metricValue(result, gate.metric), Verdict::pass, ""};
    std::string where = gate.origin.empty() ? "" : " (" + gate.origin + ")";
    if (!outcome.measured) {
        outcome.verdict = gate.onUnmeasured.value_or(gate.onBreach);
        outcome.text = toString(gate) + ": cannot be measured on these frames (an empty class or a missing layer)" +
                       (outcome.verdict == Verdict::pass ? ", so there is nothing to judge" : where);
    } else if (!gate.holdsFor(*outcome.measured)) {
        outcome.verdict = gate.onBreach;
        outcome.text = toString(gate) + ": measured " + formatNumber(*outcome.measured) + where;
    } else {
        outcome.text = toString(gate) + ": measured " + formatNumber(*outcome.measured);
    }
    return outcome;
}

}  // namespace shadecheck::compare
