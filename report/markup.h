// Text for XML and HTML documents (JUnit, SVG plots, the HTML report).
#pragma once

#include <string>
#include <string_view>

namespace shadecheck::report {

// The five markup characters as entities (& < > " '), every control character XML
// 1.0 forbids (all below 0x20 but tab, newline and carriage return) as '?', and every
// byte that is not part of well-formed UTF-8 (a Latin-1 file name, a scene's stray
// byte quoted in its error) as U+FFFD: the result is valid UTF-8 in XML text and
// attribute values, and in HTML, whatever the input.
std::string escapeMarkup(std::string_view text);

}  // namespace shadecheck::report
