// A brute-force ray-Bezier solve for tests: every crossing, by subdivision, no Newton.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

#include <glm/glm.hpp>

#include "scenes/bezier_patch.h"

namespace shadecheck::test_support {

using glm::dvec3;
using scenes::ControlNet;

// A patch lies in the convex hull of its control points, so a sub-patch whose points'
// box, seen along the ray, does not contain the ray cannot meet it. Halving boxes that
// can until they are below `resolution` finds every crossing, with no derivatives and
// no starting guess: independent of Newton. (Affine maps commute with Bezier
// evaluation, so the eye-space nets are the transformed control points.)
inline std::array<dvec3, 4> halve(const std::array<dvec3, 4>& p, bool second) {
    const dvec3 a = 0.5 * (p[0] + p[1]), b = 0.5 * (p[1] + p[2]), c = 0.5 * (p[2] + p[3]);
    const dvec3 ab = 0.5 * (a + b), bc = 0.5 * (b + c), mid = 0.5 * (ab + bc);
    return second ? std::array<dvec3, 4>{mid, bc, c, p[3]} : std::array<dvec3, 4>{p[0], a, ab, mid};
}
inline ControlNet split(const ControlNet& net, bool alongU, bool second) {
    ControlNet out;
    for (int line = 0; line < 4; ++line) {
        std::array<dvec3, 4> curve;
        for (int k = 0; k < 4; ++k) curve[k] = net[alongU ? 4 * line + k : 4 * k + line];
        curve = halve(curve, second);
        for (int k = 0; k < 4; ++k) out[alongU ? 4 * line + k : 4 * k + line] = curve[k];
    }
    return out;
}

// Every t >= tnear at which the ray meets one of the nets, to within resolution, sorted
// (a crossing found in several neighbouring boxes once).
inline std::vector<double> bezierCrossings(const std::vector<ControlNet>& nets, dvec3 o, dvec3 d, double tnear, double resolution) {
    const dvec3 unitD = glm::normalize(d);
    // Two directions across the ray: a point q is on it when both (q - o).e are 0.
    const dvec3 e1 = glm::normalize(glm::cross(unitD, std::abs(unitD.x) < 0.9 ? dvec3(1, 0, 0) : dvec3(0, 1, 0)));
    const dvec3 e2 = glm::cross(unitD, e1);
    std::vector<double> leaves;
    std::vector<ControlNet> stack;
    for (const ControlNet& net : nets) {
        stack.push_back(net);
        while (!stack.empty()) {
            const ControlNet n = stack.back();
            stack.pop_back();
            double lo1 = 1e300, hi1 = -1e300, lo2 = 1e300, hi2 = -1e300, loT = 1e300, hiT = -1e300, extent = 0.0;
            for (const dvec3& p : n) {
                const dvec3 q = p - o;
                lo1 = std::min(lo1, glm::dot(q, e1)), hi1 = std::max(hi1, glm::dot(q, e1));
                lo2 = std::min(lo2, glm::dot(q, e2)), hi2 = std::max(hi2, glm::dot(q, e2));
                loT = std::min(loT, glm::dot(q, unitD)), hiT = std::max(hiT, glm::dot(q, unitD));
                extent = std::max(extent, glm::length(p - n[0]));
            }
            if (lo1 > 0 || hi1 < 0 || lo2 > 0 || hi2 < 0 || hiT < tnear * glm::length(d)) continue;
            if (extent < resolution) {
                leaves.push_back(0.5 * (loT + hiT) / glm::length(d));
                continue;
            }
            const bool alongU = glm::length(n[3] - n[0]) + glm::length(n[15] - n[12]) >=
                                glm::length(n[12] - n[0]) + glm::length(n[15] - n[3]);
            stack.push_back(split(n, alongU, true));
            stack.push_back(split(n, alongU, false));
        }
    }
    std::sort(leaves.begin(), leaves.end());
    std::vector<double> crossings;
    for (double t : leaves)
        if (crossings.empty() || (t - crossings.back()) * glm::length(d) > 10.0 * resolution) crossings.push_back(t);
    return crossings;
}

}  // namespace shadecheck::test_support
