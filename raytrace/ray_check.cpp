#include "raytrace/ray_check.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace shadecheck::raytrace {

namespace {

// !(|c| <= bound) is also true for NaN.
bool withinRange(glm::vec3 v) {
    return std::abs(v.x) <= largestRayCoordinate && std::abs(v.y) <= largestRayCoordinate &&
           std::abs(v.z) <= largestRayCoordinate;
}

std::string text(float value) {
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%.9g", static_cast<double>(value));
    return buffer;
}

std::string text(glm::vec3 v) { return "(" + text(v.x) + ", " + text(v.y) + ", " + text(v.z) + ")"; }

}  // namespace

bool isValidRay(glm::vec3 origin, glm::vec3 direction, float tnear, float tfar) {
    return withinRange(origin) && withinRange(direction) && tnear >= 0.0f && tnear <= tfar;
}

std::string describeRay(int lane, glm::vec3 origin, glm::vec3 direction, float tnear, float tfar) {
    std::string ray = "lane " + std::to_string(lane) + ": origin " + text(origin) + " direction " + text(direction) +
                      " tnear " + text(tnear) + " tfar " + text(tfar);
    std::string problem;
    if (!withinRange(origin)) problem = "origin not finite or beyond " + text(largestRayCoordinate);
    else if (!withinRange(direction)) problem = "direction not finite or beyond " + text(largestRayCoordinate);
    else if (!(tnear >= 0.0f)) problem = "tnear not >= 0";
    else if (!(tnear <= tfar)) problem = "tnear not <= tfar";
    return problem.empty() ? ray : ray + ": " + problem;
}

namespace detail {

void rayCheckFailed(const char* call, const char* file, int line, const std::string& ray) {
    std::fprintf(stderr, "%s:%d: ray check failed before %s: %s\n", file, line, call, ray.c_str());
    std::fflush(stderr);
    std::abort();
}

}  // namespace detail

}  // namespace shadecheck::raytrace
