// Tests of the bicubic Bezier patch: corners, derivatives against finite differences, limit normals.
#include "scenes/bezier_patch.h"

#include <cmath>
#include <random>

#include <glm/glm.hpp>
#include <gtest/gtest.h>

namespace shadecheck::scenes {
namespace {

// A bumpy net: P_rc = (c, r, z_rc) with a pseudo-random height, so no derivative vanishes.
ControlNet bumpy() {
    ControlNet net;
    std::mt19937 random(7);
    std::uniform_real_distribution<double> height(-0.5, 0.5);
    for (int r = 0; r < 4; ++r)
        for (int c = 0; c < 4; ++c) net[4 * r + c] = {double(c), double(r), height(random)};
    return net;
}

TEST(BezierPatch, InterpolatesItsFourCorners) {
    const ControlNet net = bumpy();
    EXPECT_EQ(evaluatePatch(net, 0.0, 0.0).position, net[0]);
    EXPECT_EQ(evaluatePatch(net, 1.0, 0.0).position, net[3]);
    EXPECT_EQ(evaluatePatch(net, 0.0, 1.0).position, net[12]);
    EXPECT_EQ(evaluatePatch(net, 1.0, 1.0).position, net[15]);
}

TEST(BezierPatch, DerivativesAgreeWithCentralDifferences) {
    const ControlNet net = bumpy();
    const double h = 1e-5;
    // Also outside [0, 1]^2: Newton evaluates the polynomial's extension there.
    for (double u : {-0.2, 0.0, 0.3, 0.77, 1.0, 1.1}) {
        for (double v : {-0.1, 0.0, 0.5, 0.9, 1.0, 1.2}) {
            const PatchSample s = evaluatePatch(net, u, v);
            const glm::dvec3 du = (evaluatePatch(net, u + h, v).position - evaluatePatch(net, u - h, v).position) / (2 * h);
            const glm::dvec3 dv = (evaluatePatch(net, u, v + h).position - evaluatePatch(net, u, v - h).position) / (2 * h);
            const glm::dvec3 duv = (evaluatePatch(net, u + h, v).dv - evaluatePatch(net, u - h, v).dv) / (2 * h);
            // Central differences of a cubic err by h^2/6 |S'''| ~ 1e-10, rounding by 1e-16/h.
            EXPECT_LT(glm::length(s.du - du), 1e-8) << s << " at " << u << ", " << v;
            EXPECT_LT(glm::length(s.dv - dv), 1e-8) << s << " at " << u << ", " << v;
            EXPECT_LT(glm::length(s.duv - duv), 1e-8) << s << " at " << u << ", " << v;
        }
    }
}

TEST(BezierPatch, CollapsedEdgeGivesTheLimitNormalFromInside) {
    // A cone-like patch: row 0 is the apex (0, 0, 1), rows fan out below it, so
    // dS/du = 0 along v = 0 and the cross product vanishes there.
    ControlNet net;
    for (int c = 0; c < 4; ++c) {
        const double a = 0.5 * M_PI * c / 3.0;
        net[c] = {0.0, 0.0, 1.0};
        for (int r = 1; r < 4; ++r) net[4 * r + c] = {r * std::cos(a), r * std::sin(a), 1.0 - 0.1 * r * r};
    }
    for (double u : {0.0, 0.4, 1.0}) {
        const PatchSample atApex = evaluatePatch(net, u, 0.0);
        ASSERT_EQ(glm::length(atApex.du), 0.0);
        const glm::dvec3 limit = glm::normalize(outwardNormal(atApex, u, 0.0));
        const double v = 1e-7;  // just inside: the ordinary normal, nearly the limit
        const glm::dvec3 inside = glm::normalize(outwardNormal(evaluatePatch(net, u, v), u, v));
        EXPECT_TRUE(std::isfinite(limit.x) && std::isfinite(limit.y) && std::isfinite(limit.z));
        EXPECT_LT(glm::length(limit - inside), 1e-6) << "u = " << u;
    }
}

TEST(BezierPatch, NoNormalIsALogicError) {
    ControlNet flat;
    flat.fill(glm::dvec3(1.0, 2.0, 3.0));  // every point the same: no direction at all
    EXPECT_THROW(outwardNormal(evaluatePatch(flat, 0.5, 0.5), 0.5, 0.5), std::logic_error);
}

}  // namespace
}  // namespace shadecheck::scenes
