// How long work tells its caller how far it is, for a progress bar.
#pragma once

#include <cstddef>
#include <functional>
#include <string_view>

namespace shadecheck::verify {

// Called after each finished step with (done, total).
using Progress = std::function<void(std::size_t done, std::size_t total)>;

// The same, for work in stages: (what is being done, steps done, steps in all).
using StagedProgress = std::function<void(std::string_view stage, std::size_t done, std::size_t total)>;

}  // namespace shadecheck::verify
