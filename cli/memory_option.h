// --memory-limit: the memory a command may hold, against verify/memory_budget.h's estimate.
#pragma once

#include <cstddef>
#include <optional>
#include <string>

#include <CLI/CLI.hpp>

#include "verify/memory_budget.h"

namespace shadecheck::cli {

struct MemoryLimitOption {
    std::string text;  // empty: MemAvailable

    void addTo(CLI::App& command);
    // Throws verify::MemoryBudgetError (one line, exit 4) when the estimate exceeds the
    // limit: --memory-limit, else the kernel's MemAvailable (no check where neither is
    // known). Throws CLI::ValidationError for a malformed --memory-limit.
    void check(const verify::MemoryEstimate& estimate) const;
};

// "4G", "512M", "1.5G", "64K", "1000000" (bytes): K, M, G and T are powers of 1024.
// Throws CLI::ValidationError naming the option for anything else.
std::size_t parseMemorySize(const std::string& text);

}  // namespace shadecheck::cli
