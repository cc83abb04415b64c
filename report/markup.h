// Text for XML and HTML documents (JUnit, SVG plots, the HTML report).
#pragma once

#include <string>
#include <string_view>

namespace shadecheck::report {

// The five markup characters as entities (& < > " '), and every control character XML
// 1.0 forbids (all below 0x20 but tab, newline and carriage return) as '?': the result
// is valid in XML text and attribute values, and in HTML, whatever the input.
std::string escapeMarkup(std::string_view text);

}  // namespace shadecheck::report
