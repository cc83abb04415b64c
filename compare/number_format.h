// Numbers as shadecheck's messages and reports print them (printf's %g and %f).
#pragma once

#include <string>

namespace shadecheck::compare {

// printf's "%.{significantDigits}g": 6 digits for gate bounds and measurements, fewer
// where a table or caption has no room (3 in the kill matrix, 4 in the highlight law).
std::string formatNumber(double value, int significantDigits = 6);

// printf's "%.{decimals}f": angles and peaks in captions.
std::string formatFixed(double value, int decimals);

}  // namespace shadecheck::compare
