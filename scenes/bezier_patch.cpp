#include "scenes/bezier_patch.h"

#include <cmath>
#include <ostream>
#include <stdexcept>
#include <string>

namespace shadecheck::scenes {

namespace {

// Bernstein polynomials of degree 3 and 2 at t.
std::array<double, 4> cubicBasis(double t) {
    const double s = 1.0 - t;
    return {s * s * s, 3.0 * t * s * s, 3.0 * t * t * s, t * t * t};
}
std::array<double, 3> quadraticBasis(double t) {
    const double s = 1.0 - t;
    return {s * s, 2.0 * t * s, t * t};
}

// Each row of the net as a cubic Bezier curve in u, at u: the points the column in v
// interpolates.
std::array<glm::dvec3, 4> rowPoints(const ControlNet& net, double u) {
    const auto bu = cubicBasis(u);
    std::array<glm::dvec3, 4> rowPoint{};
    for (int r = 0; r < 4; ++r) {
        for (int c = 0; c < 4; ++c) rowPoint[r] += bu[c] * net[4 * r + c];
    }
    return rowPoint;
}

}  // namespace

PatchSample evaluatePatch(const ControlNet& net, double u, double v) {
    // Each row is a cubic Bezier curve in u. The derivative of a cubic Bezier curve is
    // 3 times the quadratic Bezier curve of its control points' differences, which is
    // exactly zero on a row collapsed to one point.
    const std::array<glm::dvec3, 4> rowPoint = rowPoints(net, u);
    const auto du = quadraticBasis(u);
    std::array<glm::dvec3, 4> rowTangent{};
    for (int r = 0; r < 4; ++r) {
        for (int c = 0; c < 3; ++c) rowTangent[r] += 3.0 * du[c] * (net[4 * r + c + 1] - net[4 * r + c]);
    }
    const auto bv = cubicBasis(v);
    const auto dv = quadraticBasis(v);
    PatchSample s;
    for (int r = 0; r < 4; ++r) {
        s.position += bv[r] * rowPoint[r];
        s.du += bv[r] * rowTangent[r];
    }
    for (int r = 0; r < 3; ++r) {
        s.dv += 3.0 * dv[r] * (rowPoint[r + 1] - rowPoint[r]);
        s.duv += 3.0 * dv[r] * (rowTangent[r + 1] - rowTangent[r]);
    }
    return s;
}

glm::dvec3 evaluatePatchPoint(const ControlNet& net, double u, double v) {
    // evaluatePatch without the derivatives: keep the two in step.
    const std::array<glm::dvec3, 4> rowPoint = rowPoints(net, u);
    const auto bv = cubicBasis(v);
    glm::dvec3 position{0.0};
    for (int r = 0; r < 4; ++r) position += bv[r] * rowPoint[r];
    return position;
}

glm::dvec3 outwardNormal(const PatchSample& s, double u, double v) {
    // On an edge v = v0 where the patch collapses to a point, dS/du = 0 and the cross
    // product vanishes. Taylor in v: dS/du(u, v) = (v - v0) d2S/dudv(u, v0) + O((v - v0)^2),
    // so dS/du x dS/dv -> (v - v0) (d2S/dudv x dS/dv): the limit normal from inside the
    // patch is +-(d2S/dudv x dS/dv), + at v0 = 0 and - at v0 = 1; likewise in u.
    // The teapot's patches span 0.1 to 3 units and one grid step (1/512) away from such
    // an edge the derivative is still ~1e-3, so the threshold only catches the collapsed edges.
    constexpr double collapsed = 1e-9;
    glm::dvec3 normal = glm::cross(s.du, s.dv);
    if (glm::length(s.du) < collapsed)
        normal = (v < 0.5 ? 1.0 : -1.0) * glm::cross(s.duv, s.dv);
    else if (glm::length(s.dv) < collapsed)
        normal = (u < 0.5 ? 1.0 : -1.0) * glm::cross(s.du, s.duv);
    if (!(glm::length(normal) > 0.0) || !std::isfinite(glm::length(normal)))
        throw std::logic_error("Bezier patch has no normal at (u, v) = (" + std::to_string(u) + ", " +
                               std::to_string(v) + ")");
    return normal;
}

std::ostream& operator<<(std::ostream& out, const PatchSample& s) {
    auto put = [&out](const glm::dvec3& p) { out << "(" << p.x << ", " << p.y << ", " << p.z << ")"; };
    out << "S = ";
    put(s.position);
    out << " dS/du = ";
    put(s.du);
    out << " dS/dv = ";
    put(s.dv);
    return out;
}

}  // namespace shadecheck::scenes
