// A bicubic Bezier patch: its point, partial derivatives and outward normal at (u, v).
#pragma once

#include <array>
#include <iosfwd>

#include <glm/glm.hpp>

namespace shadecheck::scenes {

// 16 control points P_rc in row-major order (entry 4r + c). u runs along a row (column
// index c), v from row to row: S(u, v) = sum_r sum_c B_r(v) B_c(u) P_rc, B the cubic
// Bernstein polynomials.
using ControlNet = std::array<glm::dvec3, 16>;

// S and its derivatives at one (u, v), in double. Defined for any (u, v), also outside
// [0, 1]^2 (the polynomial's extension, which Newton iteration may visit).
struct PatchSample {
    glm::dvec3 position{0.0};
    glm::dvec3 du{0.0};    // dS/du
    glm::dvec3 dv{0.0};    // dS/dv
    glm::dvec3 duv{0.0};   // d2S/dudv: gives the limit normal where a patch edge collapses
};

PatchSample evaluatePatch(const ControlNet& net, double u, double v);

// evaluatePatch's position alone, by the same operations in the same order, so the same
// bits (tests/test_teapot_patches.cpp), for a third of the work: where only points are
// needed (the tracer's grid of a patch, raytrace/teapot_surface.cpp).
glm::dvec3 evaluatePatchPoint(const ControlNet& net, double u, double v);

// The outward normal (not unit): dS/du x dS/dv, or on an edge collapsed to one point
// (the teapot's knob top and bottom centre, where dS/du or dS/dv vanishes) its limit
// from inside the patch, +-(d2S/dudv x dS/dv) or +-(dS/du x d2S/dudv).
// Throws std::logic_error where neither gives a direction (no patch of the teapot).
glm::dvec3 outwardNormal(const PatchSample& sample, double u, double v);

std::ostream& operator<<(std::ostream& out, const PatchSample& sample);

}  // namespace shadecheck::scenes
