// A gate: one measured metric held against a bound, e.g. `interior.max <= 1e-4`.
#pragma once

#include <optional>
#include <ostream>
#include <stdexcept>
#include <string>
#include <string_view>

#include "compare/result.h"
#include "compare/verdict.h"

namespace shadecheck::compare {

enum class GateOp { less, lessEqual, greater, greaterEqual, equal };

// "<", "<=", ">", ">=", "==".
std::string_view toString(GateOp op);
std::optional<GateOp> parseGateOp(std::string_view text);

struct Gate {
    // Which comparison of a run the gate reads, e.g. "implementation" or "model" in
    // `verify`; empty: the caller's default. compare() knows one comparison only, so
    // it is the caller that picks the Result a gate is evaluated on.
    std::string comparison;
    std::string metric;  // CLASS.METRIC, one of metricNames()
    GateOp op = GateOp::lessEqual;
    double value = 0.0;
    Verdict onBreach = Verdict::fail;  // fail, or warn for a warning gate
    // The verdict when the metric cannot be measured (an empty class); nullopt: as a
    // breach. A gate a user wrote stays a breach; verify's built-in budget gate warns,
    // since a frame with nothing to judge is no evidence of a bug.
    std::optional<Verdict> onUnmeasured;
    std::string origin;                // where it was stated: "--gate", "scene.test:12:1"

    bool holdsFor(double measured) const;
};

// "model.missed_highlight.count >= 1".
std::string toString(const Gate& gate);
std::ostream& operator<<(std::ostream& out, const Gate& gate);

// Thrown for a gate that cannot be read: bad syntax, unknown metric, a bound that is
// not a finite number. The message quotes the text and says what was expected.
struct GateError : std::invalid_argument {
    using std::invalid_argument::invalid_argument;
};

// "[COMPARISON.]CLASS.METRIC" split into its comparison prefix (maybe empty) and its
// metric. COMPARISON is a word of lower-case letters and '_' that is not itself a class
// name. Throws GateError when the metric is not one of metricNames().
struct GateMetric {
    std::string comparison;
    std::string metric;
};
GateMetric parseGateMetric(std::string_view text);

// The other two words of a gate: its operator and its bound (a finite number). Each
// throws GateError quoting the word and saying what was expected.
GateOp parseGateOpWord(std::string_view word);
double parseGateBound(std::string_view word);

// Reads "[COMPARISON.]CLASS.METRIC OP VALUE", spaces optional around OP: the form of
// `--gate interior.max<=1e-3` and `--gate "model.missed_highlight.count >= 1"`.
// Throws GateError.
Gate parseGate(std::string_view text, Verdict onBreach = Verdict::fail, std::string origin = "--gate");

// A gate evaluated on one Result.
struct GateOutcome {
    Gate gate;
    std::optional<double> measured;  // nullopt: the metric could not be computed
    Verdict verdict = Verdict::pass;
    std::string text;  // one line: the gate, what was measured, and where it was stated
};

// A metric that cannot be computed for this result (metrics.h: an empty class, missing
// layers) breaches the gate (or gets onUnmeasured): a gate must never pass on a figure
// it does not have. A NaN measurement breaches it (no comparison holds for it).
GateOutcome evaluate(const Gate& gate, const Result& result);

}  // namespace shadecheck::compare
