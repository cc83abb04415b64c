// Bit-for-bit equality of floats and vectors, for the tests that hold a fast path to its
// plain one (NaN equals NaN of the same bits, 0 and -0 differ).
#pragma once

#include <bit>
#include <cstdint>

#include <glm/glm.hpp>

namespace shadecheck::test_support {

inline bool sameBits(float a, float b) { return std::bit_cast<std::uint32_t>(a) == std::bit_cast<std::uint32_t>(b); }

inline bool sameBits(glm::vec3 a, glm::vec3 b) {
    return sameBits(a.x, b.x) && sameBits(a.y, b.y) && sameBits(a.z, b.z);
}

}  // namespace shadecheck::test_support
