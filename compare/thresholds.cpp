// Validation and printing of idiff's thresholds.
#include "compare/thresholds.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace shadecheck::compare {

namespace {

void check(double value, const char* option, bool infinityAllowed, double upper) {
    bool bad = std::isnan(value) || value < 0.0 || value > upper ||
               (std::isinf(value) && !infinityAllowed);
    if (bad) {
        std::string limit = upper < std::numeric_limits<double>::infinity()
                                ? " between 0 and " + std::to_string(static_cast<int>(upper))
                                : (infinityAllowed ? " >= 0 (or inf)" : " >= 0 and finite");
        throw std::invalid_argument(std::string(option) + " must be" + limit + ", got " +
                                    std::to_string(value));
    }
}

}  // namespace

void validate(const Thresholds& t) {
    constexpr double inf = std::numeric_limits<double>::infinity();
    check(t.fail, "--fail", false, inf);
    check(t.failRelative, "--failrelative", false, inf);
    check(t.failPercent, "--failpercent", false, 100.0);
    check(t.hardFail, "--hardfail", true, inf);
    check(t.warn, "--warn", false, inf);
    check(t.warnRelative, "--warnrelative", false, inf);
    check(t.warnPercent, "--warnpercent", false, 100.0);
    check(t.hardWarn, "--hardwarn", true, inf);
}

std::ostream& operator<<(std::ostream& out, const Thresholds& t) {
    return out << "fail " << t.fail << " failrelative " << t.failRelative << " failpercent "
               << t.failPercent << " hardfail " << t.hardFail << " allowfailures "
               << t.allowFailures << " warn " << t.warn << " warnrelative " << t.warnRelative
               << " warnpercent " << t.warnPercent << " hardwarn " << t.hardWarn;
}

}  // namespace shadecheck::compare
