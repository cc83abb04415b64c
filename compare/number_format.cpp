#include "compare/number_format.h"

#include <cstdio>

namespace shadecheck::compare {

std::string formatNumber(double value, int significantDigits) {
    char buffer[64];
    std::snprintf(buffer, sizeof buffer, "%.*g", significantDigits, value);
    return buffer;
}

std::string formatFixed(double value, int decimals) {
    // A %f of 1e300 is 300 digits long: a buffer that always holds it.
    char buffer[400];
    std::snprintf(buffer, sizeof buffer, "%.*f", decimals, value);
    return buffer;
}

}  // namespace shadecheck::compare
