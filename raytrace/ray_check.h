// The rays Embree accepts, and the check of every ray before it is handed over.
#pragma once

#include <string>

#include <embree3/rtcore.h>
#include <glm/glm.hpp>

namespace shadecheck::raytrace {

// The largest origin or direction coordinate Embree 3 takes: its RayK::valid() asks
// |org|, |dir| <= FLT_LARGE = 1.844e18 per component (2^64 / 10, its "valid input"
// range), and Debian's build asserts it (an abort, exit 134). Its BVH builders leave out
// triangles with a vertex beyond the same bound, so no hit lies outside it either.
inline constexpr float largestRayCoordinate = 1.844e18f;

// Whether the ray is one Embree takes and the tracer means: origin and direction
// finite with every coordinate within largestRayCoordinate, 0 <= tnear <= tfar (tfar
// may be +infinity; neither may be NaN).
bool isValidRay(glm::vec3 origin, glm::vec3 direction, float tnear, float tfar);

// "lane 3: origin (0, 0, 0) direction (1e+19, 0, 0) tnear 0 tfar 1: direction beyond
// 1.844e18", for the check's message and for tests.
std::string describeRay(int lane, glm::vec3 origin, glm::vec3 direction, float tnear, float tfar);

namespace detail {

// Prints "file:line: ray check failed before <call>: <describeRay>" to stderr and aborts.
[[noreturn]] void rayCheckFailed(const char* call, const char* file, int line, const std::string& ray);

// Every active lane (valid[i] != 0) of a packet of 16.
template <typename Ray16>
void checkRays16(const int* valid, const Ray16& rays, const char* call, const char* file, int line) {
    for (int i = 0; i < 16; ++i) {
        if (valid[i] == 0) continue;
        const glm::vec3 origin(rays.org_x[i], rays.org_y[i], rays.org_z[i]);
        const glm::vec3 direction(rays.dir_x[i], rays.dir_y[i], rays.dir_z[i]);
        if (isValidRay(origin, direction, rays.tnear[i], rays.tfar[i])) continue;
        rayCheckFailed(call, file, line, describeRay(i, origin, direction, rays.tnear[i], rays.tfar[i]));
    }
}

}  // namespace detail

}  // namespace shadecheck::raytrace

// Debug builds check every ray before each Embree call, and so do sanitizer builds
// (RelWithDebInfo, where NDEBUG is set: raytrace/CMakeLists.txt defines
// SHADECHECK_CHECK_RAYS for them); Release builds do not pay for it.
#if !defined(NDEBUG) && !defined(SHADECHECK_CHECK_RAYS)
#define SHADECHECK_CHECK_RAYS 1
#endif

// RAYTRACE_CHECK_RAYS16(valid, rays, "rtcOccluded16"): aborts with the first active
// lane's ray (lane, origin, direction, tnear, tfar) that isValidRay refuses.
#if defined(SHADECHECK_CHECK_RAYS)
#define RAYTRACE_CHECK_RAYS16(valid, rays, call) \
    ::shadecheck::raytrace::detail::checkRays16((valid), (rays), (call), __FILE__, __LINE__)
#else
#define RAYTRACE_CHECK_RAYS16(valid, rays, call) ((void)0)
#endif
