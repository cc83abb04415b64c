// Tests that numbers the parser derives stay finite and usable in 32-bit float.
#pragma once

#include <string>

#include <glm/glm.hpp>

namespace shadecheck::scenes {

// Lengths a vector that the engines normalize may have, and the most a transform may
// stretch or shrink: their squares stay inside float's normal range (1.2e-38..3.4e38)
// with room to spare, so glm::normalize's inversesqrt(dot(v, v)) never sees 0 or inf.
inline constexpr double minVectorLength = 1e-18;
inline constexpr double maxVectorLength = 1e18;

enum class LengthProblem { none, zero, tooShort, tooLong };
// Measured in double, so that the check itself cannot underflow or overflow.
LengthProblem lengthProblem(glm::vec3 v);
double lengthOf(glm::vec3 v);

bool isFinite(glm::vec3 v);
bool isFinite(const glm::mat4& m);

// Bounds on |A v| / |v| for the upper 3x3 A of `transform`: `most` >= its largest
// singular value (the Frobenius norm of A), `least` <= its smallest (1 / the Frobenius
// norm of A^-1); least is 0 for a singular A. In double.
struct Stretch {
    double most;
    double least;
};
Stretch stretchOf(const glm::mat4& transform);

// "1e-30", "2.5": three significant digits, for messages.
std::string shortNumber(double value);

}  // namespace shadecheck::scenes
