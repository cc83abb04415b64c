// Pass, warn or fail from the overall statistics and idiff's thresholds, and its exit code.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "compare/error_stats.h"
#include "compare/thresholds.h"

namespace shadecheck::compare {

// error: a case of a run that could not be run at all (its scene did not parse or its
// OBJ is missing); never the verdict of a comparison. The order is the severity.
enum class Verdict { pass, warn, fail, error };

// "pass", "warn", "fail", "error".
std::string_view toString(Verdict verdict);

// idiff's exit codes: 0 pass, 1 warn, 2 fail; 4 (input error) for error: a run with a
// case that could not be run is incomplete, whatever the others say. (NotComparableError
// is 3: cli/ maps it, the library only throws it.)
int exitCode(Verdict verdict);

// The worse of two verdicts (error > fail > warn > pass), for aggregating gates and cases.
Verdict worse(Verdict a, Verdict b);

// One line of why a comparison is not a pass, and which verdict that line causes.
struct Reason {
    Verdict level = Verdict::fail;  // warn or fail
    std::string text;               // "3 pixels (18.8%) over --fail 1e-06 (allowed: ...)"
};

struct Decision {
    Verdict verdict = Verdict::pass;
    std::vector<Reason> reasons;  // failures first, then warnings; empty for a pass
};

// With N the measured pixels of `overall` (percentages are of N), in this order:
// FAIL when
//   - some compared value is NaN or infinite in either frame (nonFinitePixels > 0): a
//     render that produced NaN is broken whatever its other pixels say (idiff passes it);
//   - max error > hardFail, whatever allowFailures says (idiff lets -allowfailures
//     override -hardfail, and only looks at -hardfail once some pixel failed);
//   - failPixels > allowFailures and 100 failPixels / N > failPercent: failures are
//     tolerated when either option covers them (idiff's meaning of both);
// else WARN when
//   - failPixels > 0 (failures tolerated by allowFailures or failPercent are reported,
//     never passed silently);
//   - max error > hardWarn;
//   - 100 warnPixels / N > warnPercent;
// (all of these also when nothing failed: idiff never warns unless some pixel failed);
// else PASS. All comparisons are strict, as idiff's.
Decision decide(const ErrorStats& overall, const Thresholds& thresholds);

}  // namespace shadecheck::compare
