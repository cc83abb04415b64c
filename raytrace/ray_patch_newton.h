// Newton iteration for where a ray meets one bicubic Bezier patch, from a nearby guess.
#pragma once

#include <iosfwd>
#include <optional>

#include <glm/glm.hpp>

#include "scenes/bezier_patch.h"

namespace shadecheck::raytrace {

// A root (t, u, v) of o + t d = S(u, v). (u, v) may lie outside [0, 1]^2: the
// polynomial's extension; whoever calls decides what that means (teapot_surface.h).
struct RayPatchRoot {
    double t = 0.0;
    double u = 0.0;
    double v = 0.0;
    int iterations = 0;  // Newton steps taken
};

// The most Newton steps tried: quadratic convergence from the fine tessellation's guess
// needs 2-4 (docs/PRECISION.md, "The true teapot"); a grazing ray's far guess creeps in
// by at most maxNewtonStride a step first. More means no root nearby.
inline constexpr int maxNewtonSteps = 24;
inline constexpr double maxNewtonStride = 0.125;

// Newton's method on F(t, u, v) = o + t d - S(u, v) from (u0, v0), t0 the projection
// of S(u0, v0) onto the ray, each step at most maxNewtonStride in u and v.
// Converged when |F| <= tolerance (units of o). nullopt when
// it does not converge in maxNewtonSteps, the Jacobian is singular (a grazing ray) or a
// step leaves the patch's neighbourhood (|u|, |v| beyond 1 outside [0, 1]).
std::optional<RayPatchRoot> solveRayPatch(const scenes::ControlNet& net, glm::dvec3 o, glm::dvec3 d, double u0,
                                          double v0, double tolerance);

std::ostream& operator<<(std::ostream& out, const RayPatchRoot& root);

}  // namespace shadecheck::raytrace
