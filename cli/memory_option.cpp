#include "cli/memory_option.h"

#include <charconv>
#include <cmath>

namespace shadecheck::cli {

void MemoryLimitOption::addTo(CLI::App& command) {
    command.add_option("--memory-limit", text,
                       "Refuse (exit 4) before any work when the estimated peak memory exceeds this, e.g. 4G or "
                       "512M (default: MemAvailable of /proc/meminfo)");
}

void MemoryLimitOption::check(const verify::MemoryEstimate& estimate) const {
    if (!text.empty()) {
        verify::checkMemoryBudget(estimate, parseMemorySize(text), "--memory-limit " + text);
    } else if (const std::optional<std::size_t> available = verify::availableMemory()) {
        verify::checkMemoryBudget(estimate, *available, "memory available (MemAvailable; --memory-limit sets it)");
    }
}

std::size_t parseMemorySize(const std::string& text) {
    const char* begin = text.data();
    const char* end = begin + text.size();
    double number = 0.0;
    const auto [rest, error] = std::from_chars(begin, end, number);
    double scale = 1.0;
    const std::string unit(rest, end);
    if (unit == "K") scale = 1024.0;
    if (unit == "M") scale = 1024.0 * 1024.0;
    if (unit == "G") scale = 1024.0 * 1024.0 * 1024.0;
    if (unit == "T") scale = 1024.0 * 1024.0 * 1024.0 * 1024.0;
    const bool unitOk = unit.empty() || scale > 1.0;
    const double bytes = number * scale;
    if (error != std::errc() || rest == begin || !unitOk || !std::isfinite(bytes) || bytes < 1.0 || bytes > 1e18) {
        throw CLI::ValidationError("--memory-limit", "expected a size such as 4G, 512M or 1000000 (bytes; K, M, G, T "
                                                     "are powers of 1024), got '" + text + "'");
    }
    return static_cast<std::size_t>(bytes);
}

}  // namespace shadecheck::cli
