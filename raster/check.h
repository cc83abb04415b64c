// Invariant checks that print both operands (DESIGN.md: "Conventions").
#pragma once

#include <sstream>
#include <stdexcept>
#include <string_view>

namespace shadecheck::raster::detail {

template <typename A, typename B>
void checkEqual(const A& a, const B& b, const char* aText, const char* bText, std::string_view what,
                const char* file, int line) {
    if (a == b) return;
    std::ostringstream message;
    message << file << ":" << line << ": check failed: " << aText << " == " << bText << " (" << a
            << " vs " << b << ")";
    if (!what.empty()) message << " for " << what;
    throw std::logic_error(message.str());
}

}  // namespace shadecheck::raster::detail

// Throws std::logic_error "file:line: check failed: a == b (1 vs 2) for <what>".
#define RASTER_CHECK_EQ(a, b, what) \
    ::shadecheck::raster::detail::checkEqual((a), (b), #a, #b, (what), __FILE__, __LINE__)
