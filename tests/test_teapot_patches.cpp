// Tests of the teapot as patches: the frame map, the triangle-to-patch map, the seams' neighbours.
#include "scenes/teapot_patches.h"

#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <set>
#include <stdexcept>
#include <utility>

#include <glm/glm.hpp>
#include <gtest/gtest.h>

#include "scenes/teapot.h"

namespace shadecheck::scenes {
namespace {

glm::dvec3 edgePoint(int patch, PatchEdge edge, double s) {
    const ControlNet& net = teapotControlNet(patch);
    switch (edge) {
    case PatchEdge::v0: return evaluatePatch(net, s, 0.0).position;
    case PatchEdge::v1: return evaluatePatch(net, s, 1.0).position;
    case PatchEdge::u0: return evaluatePatch(net, 0.0, s).position;
    case PatchEdge::u1: return evaluatePatch(net, 1.0, s).position;
    }
    return {};
}

// The point-only evaluation the tracer's grazing search uses must be evaluatePatch's
// position bit for bit: on every patch, at the level-32 grid and beyond [0, 1]^2.
TEST(TeapotPatches, PointEvaluationIsEvaluatePatchsPositionExactly) {
    auto bits = [](const glm::dvec3& p) {
        return std::array<std::uint64_t, 3>{std::bit_cast<std::uint64_t>(p.x), std::bit_cast<std::uint64_t>(p.y),
                                            std::bit_cast<std::uint64_t>(p.z)};
    };
    for (int p = 0; p < teapotPatchCount; ++p) {
        const ControlNet& net = teapotControlNet(p);
        for (int i = -4; i <= 36; ++i) {
            for (int j = -4; j <= 36; ++j) {
                const double u = double(j) / 32, v = double(i) / 32 + 1e-3 * j;
                ASSERT_EQ(bits(evaluatePatchPoint(net, u, v)), bits(evaluatePatch(net, u, v).position))
                    << "patch " << p << " (u, v) = (" << u << ", " << v << ")";
            }
        }
    }
}

TEST(TeapotPatches, MatrixAndPointMapAgree) {
    const double size = 0.37;
    const glm::dmat4 m = newellToTeapot(size);
    for (int p = 0; p < teapotPatchCount; ++p) {
        for (const glm::dvec3& q : teapotControlNet(p)) {
            const glm::dvec3 viaMatrix(m * glm::dvec4(q, 1.0));
            EXPECT_LT(glm::length(viaMatrix - newellToTeapotPoint(q, size)), 1e-15);
        }
    }
    // The knob's top and the bottom's centre, where teapot.h puts them.
    EXPECT_NEAR(newellToTeapotPoint(teapotControlNet(20)[0], size).y, 0.825 * size, 1e-15);
    EXPECT_NEAR(newellToTeapotPoint(teapotControlNet(28)[0], size).y, -0.75 * size, 1e-15);
}

TEST(TeapotPatches, TriangleCornersMapToTheirMeshVertices) {
    for (int level : {1, 3, 12}) {
        const float size = 2.0f;
        const Mesh mesh = tessellateTeapot(size, level);
        const double corners[3][2] = {{0.0, 0.0}, {1.0, 0.0}, {0.0, 1.0}};
        for (unsigned t = 0; t < mesh.triangles.size(); ++t) {
            for (int k = 0; k < 3; ++k) {
                const PatchCoordinates at = teapotPatchCoordinates(level, t, corners[k][0], corners[k][1]);
                ASSERT_GE(at.u, 0.0);
                ASSERT_LE(at.u, 1.0);
                ASSERT_GE(at.v, 0.0);
                ASSERT_LE(at.v, 1.0);
                const glm::dvec3 surface =
                    newellToTeapotPoint(evaluatePatch(teapotControlNet(at.patch), at.u, at.v).position, size);
                const glm::dvec3 vertex(mesh.positions[mesh.triangles[t][k]]);
                // The mesh holds the same point rounded to float.
                ASSERT_LT(glm::length(surface - vertex), 1e-6) << "level " << level << " triangle " << t << " corner " << k;
            }
        }
    }
    EXPECT_THROW(teapotPatchCoordinates(2, 64 * 4, 0.0, 0.0), std::out_of_range);
}

TEST(TeapotPatches, NeighboursAreMutualAndShareTheirEdgeCurve) {
    const PatchEdge edges[4] = {PatchEdge::v0, PatchEdge::v1, PatchEdge::u0, PatchEdge::u1};
    int shared = 0, open = 0;
    for (int p = 0; p < teapotPatchCount; ++p) {
        for (PatchEdge e : edges) {
            const auto next = teapotNeighbour(p, e);
            if (!next) {
                ++open;
                continue;
            }
            ++shared;
            const auto back = teapotNeighbour(next->patch, next->edge);
            ASSERT_TRUE(back) << "patch " << p << " edge " << int(e);
            EXPECT_EQ(back->patch, p);
            EXPECT_EQ(back->edge, e);
            EXPECT_EQ(back->reversed, next->reversed);
            for (double s : {0.0, 0.3, 1.0}) {
                const glm::dvec3 mine = edgePoint(p, e, s);
                const glm::dvec3 theirs = edgePoint(next->patch, next->edge, next->reversed ? 1.0 - s : s);
                EXPECT_LT(glm::length(mine - theirs), 1e-14) << "patch " << p << " edge " << int(e) << " s " << s;
            }
        }
    }
    // Open or collapsed: the rim's inner edge (4), the lid's rim (4), the knob's top and
    // the bottom's centre (8 collapsed), the spout's two ends and the handle's two ends (8).
    EXPECT_EQ(open, 24);
    EXPECT_EQ(shared, 4 * teapotPatchCount - 24);
}

}  // namespace
}  // namespace shadecheck::scenes
