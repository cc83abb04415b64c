// idiff's pass/warn/fail thresholds, with idiff's option names and defaults.
#pragma once

#include <cstddef>
#include <limits>
#include <ostream>

namespace shadecheck::compare {

// Units: fail, warn, hardFail and hardWarn are absolute differences |test - reference|
// in the images' own units (linear radiance for our EXRs, level / 255 for 8-bit PNGs);
// failRelative and warnRelative are ratios; the percents are percent of the measured
// pixels (0..100).
//
// A pixel FAILS when some compared channel c has
//     |t_c - r_c| > fail   and   |t_c - r_c| / ((|t_c| + |r_c|) / 2) > failRelative,
// both strictly, on the same channel: the relative error is idiff's "symmetric mean
// relative error" (measured against idiff 2.4.7: a channel over the absolute threshold
// but under the relative one does not fail, and 0 against 0.2 has relative error 2).
// With failRelative = 0 the second test holds for every nonzero difference, so the
// rule is the absolute one. A pixel WARNS by the same rule with warn and warnRelative;
// a failing pixel usually warns too (it does whenever warn <= fail).
struct Thresholds {
    double fail = 1e-6;          // idiff -fail
    double failRelative = 0.0;   // idiff -failrelative
    double failPercent = 0.0;    // idiff -failpercent: failing pixels tolerated, in percent
    double hardFail = std::numeric_limits<double>::infinity();  // idiff -hardfail
    std::size_t allowFailures = 0;  // idiff -allowfailures: failing pixels tolerated, a count
    double warn = 1e-6;          // idiff -warn
    double warnRelative = 0.0;   // idiff -warnrelative
    double warnPercent = 0.0;    // idiff -warnpercent
    double hardWarn = std::numeric_limits<double>::infinity();  // idiff -hardwarn
};

// Throws std::invalid_argument naming the option (in idiff's spelling, "--fail") when a
// value is NaN or negative, or a percent is over 100. hardFail and hardWarn may be +inf
// (their default: no limit); the others must be finite.
void validate(const Thresholds& thresholds);

// One line, "fail 1e-06 failrelative 0 ...", for logs and test failure messages.
std::ostream& operator<<(std::ostream& out, const Thresholds& thresholds);

}  // namespace shadecheck::compare
