#include "scenes/float_checks.h"

#include <cmath>
#include <cstdio>
#include <string>

namespace shadecheck::scenes {

namespace {

double frobenius(const glm::dmat3& a) {
    double sum = 0.0;
    for (int c = 0; c < 3; ++c) sum += glm::dot(a[c], a[c]);
    return std::sqrt(sum);
}

}  // namespace

double lengthOf(glm::vec3 v) { return glm::length(glm::dvec3(v)); }

LengthProblem lengthProblem(glm::vec3 v) {
    if (v == glm::vec3(0.0f)) return LengthProblem::zero;
    double length = lengthOf(v);
    if (!(length <= maxVectorLength)) return LengthProblem::tooLong;  // NaN too
    if (length < minVectorLength) return LengthProblem::tooShort;
    return LengthProblem::none;
}

bool isFinite(glm::vec3 v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

bool isFinite(const glm::mat4& m) {
    for (int c = 0; c < 4; ++c) {
        for (int r = 0; r < 4; ++r) {
            if (!std::isfinite(m[c][r])) return false;
        }
    }
    return true;
}

Stretch stretchOf(const glm::mat4& transform) {
    const glm::dmat3 a{glm::dmat4(transform)};
    double most = frobenius(a);
    // Products of three float entries (1e-135 .. 4e115) fit a double: det is 0 only for
    // a singular A (or one as good as singular).
    double det = glm::determinant(a);
    if (det == 0.0 || !std::isfinite(det)) return {most, 0.0};
    return {most, 1.0 / frobenius(glm::inverse(a))};
}

std::string shortNumber(double value) {
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%.3g", value);
    // printf's "1e+18" and "5e-05" as the scene language writes them: "1e18", "5e-5".
    std::string text = buffer;
    std::size_t e = text.find('e');
    if (e == std::string::npos) return text;
    std::string mantissa = text.substr(0, e + 1);
    std::string exponent = text.substr(e + 1);
    std::string sign = exponent[0] == '-' ? "-" : "";
    std::size_t digits = exponent.find_first_not_of("+-0");
    return mantissa + sign + (digits == std::string::npos ? "0" : exponent.substr(digits));
}

}  // namespace shadecheck::scenes
