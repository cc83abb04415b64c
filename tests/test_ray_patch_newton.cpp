// Tests of Newton's method for a ray and one Bezier patch: the root, its convergence, its refusals.
#include "raytrace/ray_patch_newton.h"

#include <random>

#include <glm/glm.hpp>
#include <gtest/gtest.h>

namespace shadecheck::raytrace {
namespace {

// z = h(x, y) over [0, 3]^2 with a pseudo-random height net: a smooth, bumpy patch.
scenes::ControlNet bumpy() {
    scenes::ControlNet net;
    std::mt19937 random(11);
    std::uniform_real_distribution<double> height(-0.3, 0.3);
    for (int r = 0; r < 4; ++r)
        for (int c = 0; c < 4; ++c) net[4 * r + c] = {double(c), double(r), height(random)};
    return net;
}

TEST(RayPatchNewton, FindsTheRootFromANearbyGuess) {
    const scenes::ControlNet net = bumpy();
    std::mt19937 random(5);
    std::uniform_real_distribution<double> unit(0.05, 0.95), jitter(-0.01, 0.01);
    for (int k = 0; k < 200; ++k) {
        const double u = unit(random), v = unit(random);
        const glm::dvec3 target = scenes::evaluatePatch(net, u, v).position;
        const glm::dvec3 origin(1.5 + 3.0 * jitter(random), -2.0, 4.0);
        const glm::dvec3 d = target - origin;
        const auto root = solveRayPatch(net, origin, d, u + jitter(random), v + jitter(random), 1e-12);
        ASSERT_TRUE(root) << "ray " << k;
        // The patch is a graph over (x, y): one root, at the target's parameters.
        EXPECT_NEAR(root->u, u, 1e-10) << *root;
        EXPECT_NEAR(root->v, v, 1e-10) << *root;
        EXPECT_NEAR(root->t, 1.0, 1e-10) << *root;
        EXPECT_LE(root->iterations, 5) << *root;  // quadratic: 1e-2 -> 1e-4 -> 1e-8 -> 1e-16
    }
}

TEST(RayPatchNewton, AGuessOnTheRootTakesNoStep) {
    const scenes::ControlNet net = bumpy();
    const glm::dvec3 target = scenes::evaluatePatch(net, 0.25, 0.5).position;
    const auto root = solveRayPatch(net, target + glm::dvec3(0.0, 0.0, 2.0), glm::dvec3(0.0, 0.0, -1.0), 0.25, 0.5, 1e-12);
    ASSERT_TRUE(root);
    EXPECT_EQ(root->iterations, 0);
    EXPECT_NEAR(root->t, 2.0, 1e-15);
}

TEST(RayPatchNewton, ARayThatMissesHasNoRoot) {
    const scenes::ControlNet net = bumpy();
    // Parallel to the patch, well above it: Newton wanders off or finds J singular.
    EXPECT_FALSE(solveRayPatch(net, {-1.0, 1.5, 5.0}, {1.0, 0.0, 0.0}, 0.5, 0.5, 1e-12));
    // Far beside it: the root of the extension lies beyond the patch's neighbourhood.
    EXPECT_FALSE(solveRayPatch(net, {20.0, 20.0, 5.0}, {0.0, 0.0, -1.0}, 0.5, 0.5, 1e-12));
}

}  // namespace
}  // namespace shadecheck::raytrace
