// Wall-clock time for the timings verify reports (steady: immune to clock changes).
#pragma once

#include <chrono>

namespace shadecheck::verify {

using Clock = std::chrono::steady_clock;

inline double msSince(Clock::time_point start) {
    return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

}  // namespace shadecheck::verify
