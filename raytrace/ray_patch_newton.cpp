#include "raytrace/ray_patch_newton.h"

#include <algorithm>
#include <cmath>
#include <ostream>

namespace shadecheck::raytrace {

std::optional<RayPatchRoot> solveRayPatch(const scenes::ControlNet& net, glm::dvec3 o, glm::dvec3 d, double u0,
                                          double v0, double tolerance) {
    RayPatchRoot x{0.0, u0, v0, 0};
    {
        const glm::dvec3 s = scenes::evaluatePatch(net, u0, v0).position;
        x.t = glm::dot(s - o, d) / glm::dot(d, d);
    }
    for (;;) {
        const scenes::PatchSample s = scenes::evaluatePatch(net, x.u, x.v);
        const glm::dvec3 f = o + x.t * d - s.position;
        if (glm::length(f) <= tolerance) return x;
        if (x.iterations == maxNewtonSteps) return std::nullopt;
        // The Jacobian's columns are dF/dt = d, dF/du = -S_u, dF/dv = -S_v; Cramer's
        // rule on J (dt, du, dv) = -F with det J = d . (S_u x S_v).
        const glm::dvec3 n = glm::cross(s.du, s.dv);
        const double det = glm::dot(d, n);
        // Singular to working precision: the ray runs along the surface (or meets a
        // collapsed edge head on); no step is meaningful.
        if (!(std::abs(det) > 1e-14 * glm::length(d) * glm::length(n)) || !(glm::length(n) > 0.0))
            return std::nullopt;
        const glm::dvec3 r = -f;
        double dt = glm::dot(r, n) / det;
        double du = -glm::dot(d, glm::cross(r, s.dv)) / det;
        double dv = -glm::dot(d, glm::cross(s.du, r)) / det;
        // Damped: a step of more than maxNewtonStride in u or v is shortened to it, so that
        // a far guess (a grazing ray meets the surface well past the mesh) creeps towards
        // the root instead of jumping across the patch. Near the root steps are tiny and
        // this never acts: there it is Newton's quadratic convergence.
        const double stride = std::max(std::abs(du), std::abs(dv));
        if (stride > maxNewtonStride) {
            const double shorten = maxNewtonStride / stride;
            dt *= shorten, du *= shorten, dv *= shorten;
        }
        x.t += dt;
        x.u += du;
        x.v += dv;
        ++x.iterations;
        if (!std::isfinite(x.t) || !(std::abs(x.u - 0.5) <= 1.5) || !(std::abs(x.v - 0.5) <= 1.5)) return std::nullopt;
    }
}

std::ostream& operator<<(std::ostream& out, const RayPatchRoot& root) {
    return out << "t = " << root.t << " (u, v) = (" << root.u << ", " << root.v << ") after " << root.iterations
               << " steps";
}

}  // namespace shadecheck::raytrace
