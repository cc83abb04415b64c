// Tests of the refinement of tessellated teapot hits onto the Bezier surface: against a
// brute-force solve by Bezier subdivision, the normals against finite differences, the poles.
#include "raytrace/teapot_surface.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <random>
#include <vector>

#include <glm/glm.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

#include "scenes/teapot.h"
#include "support/bezier_crossings.h"

namespace shadecheck::raytrace {
namespace {

using glm::dvec3;
using scenes::ControlNet;

constexpr float size = 0.8f;

// A modelview with rotation, non-uniform scale and translation, so that the frame maps
// and the inverse transpose are exercised.
glm::dmat4 modelView() {
    glm::dmat4 m = glm::translate(glm::dmat4(1.0), dvec3(0.3, -0.2, -4.0));
    m = glm::rotate(m, 0.7, glm::normalize(dvec3(1.0, 2.0, 0.5)));
    return glm::scale(m, dvec3(1.0, 1.3, 0.9));
}

// The teapot's extent in eye space: the scale that "relative to its size" refers to.
double eyeSize(const TeapotSurface& s) { return glm::length(glm::dmat3(s.newellToEye) * dvec3(6.525, 4.0, 3.15)); }

ControlNet toEye(const ControlNet& net, const glm::dmat4& m) {
    ControlNet out;
    for (int k = 0; k < 16; ++k) out[k] = dvec3(m * glm::dvec4(net[k], 1.0));
    return out;
}

// --- the fine mesh's hit, as Embree would give it --------------------------------------
struct MeshHit {
    unsigned primID;
    double b1, b2, t;
};
std::optional<MeshHit> meshHit(const std::vector<dvec3>& positions, const scenes::Mesh& mesh, dvec3 o, dvec3 d) {
    std::optional<MeshHit> best;
    for (unsigned i = 0; i < mesh.triangles.size(); ++i) {
        const dvec3 p0 = positions[mesh.triangles[i][0]], p1 = positions[mesh.triangles[i][1]],
                    p2 = positions[mesh.triangles[i][2]];
        // Moller-Trumbore in double.
        const dvec3 e1 = p1 - p0, e2 = p2 - p0, p = glm::cross(d, e2);
        const double det = glm::dot(e1, p);
        if (std::abs(det) < 1e-300) continue;
        const dvec3 s = o - p0;
        const double b1 = glm::dot(s, p) / det;
        if (b1 < 0 || b1 > 1) continue;
        const dvec3 q = glm::cross(s, e1);
        const double b2 = glm::dot(d, q) / det;
        if (b2 < 0 || b1 + b2 > 1) continue;
        const double t = glm::dot(e2, q) / det;
        if (t > 0 && (!best || t < best->t)) best = MeshHit{i, b1, b2, t};
    }
    return best;
}

struct Fixture {
    TeapotSurface surface = makeTeapotSurface(modelView(), size);
    scenes::Mesh mesh = scenes::tessellateTeapot(size, exactTeapotLevel);
    std::vector<dvec3> eyePositions;
    std::vector<ControlNet> eyeNets;
    Fixture() {
        const glm::dmat4 m = modelView();
        for (glm::vec3 p : mesh.positions) eyePositions.push_back(dvec3(m * glm::dvec4(dvec3(p), 1.0)));
        for (int p = 0; p < scenes::teapotPatchCount; ++p) eyeNets.push_back(toEye(scenes::teapotControlNet(p), surface.newellToEye));
    }
    dvec3 surfacePoint(int patch, double u, double v) const {
        return dvec3(surface.newellToEye * glm::dvec4(scenes::evaluatePatch(scenes::teapotControlNet(patch), u, v).position, 1.0));
    }
};

TEST(TeapotSurface, RefinedHitsAgreeWithABruteForceSolve) {
    const Fixture f;
    const double scale = eyeSize(f.surface);
    // Where the ray grazes the surface within the mesh's gap of it, the mesh can miss a
    // sliver of surface: its chord length is at most 2 sqrt(2 R gap), R <= the teapot's size.
    const double sliver = 2.0 * std::sqrt(2.0 * scale * f.surface.meshGap);
    std::mt19937 random(3);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    std::uniform_int_distribution<int> anyPatch(0, scenes::teapotPatchCount - 1);
    int agreed = 0, slivers = 0, fallbacks = 0, rays = 0;
    double worst = 0.0;
    for (int k = 0; k < 400; ++k) {
        // From a random point on a sphere around the teapot to a random surface point:
        // every patch, the seams and the poles are aimed at; some targets are hidden.
        const dvec3 target = f.surfacePoint(anyPatch(random), unit(random), unit(random));
        const double z = 2 * unit(random) - 1, phi = 2 * M_PI * unit(random);
        const dvec3 from = target + 3.0 * scale * dvec3(std::sqrt(1 - z * z) * std::cos(phi), std::sqrt(1 - z * z) * std::sin(phi), z);
        const dvec3 d = target - from;
        const auto onMesh = meshHit(f.eyePositions, f.mesh, from, d);
        if (!onMesh) continue;
        ++rays;
        const auto refined = refineTeapotHit(f.surface, from, d, onMesh->primID, onMesh->b1, onMesh->b2);
        if (!refined) {
            ++fallbacks;
            continue;
        }
        ASSERT_TRUE(std::isfinite(refined->t) && std::isfinite(glm::length(refined->normal))) << *refined;
        // On the ray ...
        EXPECT_LT(glm::length(from + refined->t * d - refined->position), 1e-9 * scale) << *refined;
        // ... and the nearest crossing of the surface, by subdivision to 1e-11 size.
        const std::vector<double> crossings = test_support::bezierCrossings(f.eyeNets, from, d, 0.0, 1e-11 * scale);
        ASSERT_FALSE(crossings.empty()) << *refined;
        const double error = std::abs(crossings.front() - refined->t) * glm::length(d) / scale;
        if (error < 1e-6) {
            worst = std::max(worst, error);
            ++agreed;
            continue;
        }
        // Otherwise the refined hit is a later crossing, and all before it form a sliver.
        const auto later = std::find_if(crossings.begin(), crossings.end(),
                                        [&](double t) { return std::abs(t - refined->t) * glm::length(d) < 1e-6 * scale; });
        ASSERT_NE(later, crossings.begin());
        ASSERT_NE(later, crossings.end()) << *refined << " is no crossing found by brute force";
        EXPECT_LT((*(later - 1) - crossings.front()) * glm::length(d), sliver) << *refined;
        ++slivers;
    }
    EXPECT_GE(agreed, 350);
    EXPECT_LE(slivers + fallbacks, rays / 50) << slivers << " slivers, " << fallbacks << " fallbacks of " << rays;
    std::printf("%d rays: %d agree (worst |t - t_brute| %.3g of the size), %d slivers missed by the mesh, %d fallbacks\n",
                rays, agreed, worst, slivers, fallbacks);
}

TEST(TeapotSurface, NormalsAgreeWithFiniteDifferences) {
    const Fixture f;
    std::mt19937 random(9);
    std::uniform_real_distribution<double> inside(0.05, 0.95);
    for (int patch = 0; patch < scenes::teapotPatchCount; ++patch) {
        for (int k = 0; k < 8; ++k) {
            const double u = inside(random), v = inside(random);
            const dvec3 target = f.surfacePoint(patch, u, v);
            // Straight in along the surface normal from outside: the target is the first hit.
            const auto sample = scenes::evaluatePatch(scenes::teapotControlNet(patch), u, v);
            const dvec3 n = glm::normalize(f.surface.normalToEye * glm::cross(sample.du, sample.dv));
            const dvec3 from = target + 1e-3 * n;
            const auto onMesh = meshHit(f.eyePositions, f.mesh, from, -n);
            ASSERT_TRUE(onMesh);
            const auto refined = refineTeapotHit(f.surface, from, -n, onMesh->primID, onMesh->b1, onMesh->b2);
            ASSERT_TRUE(refined) << "patch " << patch;
            // The normal of the eye-space surface from differences of eye-space points.
            const double h = 1e-6;
            const int p = refined->where.patch;
            const double ru = refined->where.u, rv = refined->where.v;
            const dvec3 du = f.surfacePoint(p, ru + h, rv) - f.surfacePoint(p, ru - h, rv);
            const dvec3 dv = f.surfacePoint(p, ru, rv + h) - f.surfacePoint(p, ru, rv - h);
            const dvec3 expected = glm::normalize(glm::cross(du, dv));
            EXPECT_LT(glm::length(refined->normal - expected), 1e-6) << *refined;
            EXPECT_LT(glm::length(refined->position - target), 1e-9) << *refined;
        }
    }
}

TEST(TeapotSurface, KnobTopAndBottomCentreGiveTheLimitNormal) {
    const Fixture f;
    const glm::dmat3 linear(f.surface.newellToEye);
    const dvec3 up = glm::normalize(f.surface.normalToEye * dvec3(0.0, 0.0, 1.0));  // Newell's +z, eye space
    const dvec3 poles[2] = {f.surfacePoint(20, 0.3, 0.0), f.surfacePoint(28, 0.3, 0.0)};
    for (int which = 0; which < 2; ++which) {
        const dvec3 outward = which == 0 ? up : -up;
        // Straight onto the pole and beside it, along the axis: 1e-7 away the surface is
        // still flat to 1e-7 (its tilt grows linearly from the pole, by ~0.75 per unit of v).
        for (dvec3 beside : {dvec3(0.0), linear * dvec3(1e-7, 0.0, 0.0), linear * dvec3(0.0, -1e-7, 0.0)}) {
            const dvec3 from = poles[which] + beside + 0.5 * outward;
            const auto onMesh = meshHit(f.eyePositions, f.mesh, from, -outward);
            ASSERT_TRUE(onMesh);
            const auto refined = refineTeapotHit(f.surface, from, -outward, onMesh->primID, onMesh->b1, onMesh->b2);
            ASSERT_TRUE(refined) << (which == 0 ? "knob" : "bottom");
            EXPECT_TRUE(std::isfinite(refined->normal.x) && std::isfinite(refined->normal.y) && std::isfinite(refined->normal.z));
            // The knob's top and the bottom are flat around the axis: the normal is the axis.
            EXPECT_LT(glm::length(refined->normal - outward), 1e-6) << *refined;
            EXPECT_LT(glm::length(refined->position - poles[which] - beside), 1e-9) << *refined;
        }
    }
}

TEST(TeapotSurface, MeshGapConstantIsTheSampledBound) {
    // The exact level's bound is a constant (no start-up cost): it must be the sampling's
    // bits, whatever changes in the patches, the tessellation or the sampling.
    const double sampled = sampleNewellMeshGap(exactTeapotLevel);
    const double constant = newellMeshGap(exactTeapotLevel);
    EXPECT_EQ(std::bit_cast<std::uint64_t>(constant), std::bit_cast<std::uint64_t>(sampled))
        << std::hexfloat << "constant " << constant << ", sampled " << sampled;
    // Other levels are sampled (once per process).
    EXPECT_EQ(std::bit_cast<std::uint64_t>(newellMeshGap(16)), std::bit_cast<std::uint64_t>(sampleNewellMeshGap(16)));
}

TEST(TeapotSurface, MeshGapBoundsTheFineMeshsDistance) {
    // The bound falls as 1/level^2, as a chord's sag does.
    const double g16 = makeTeapotSurface(glm::dmat4(1.0), 2.0f, 16).meshGap;
    const double g32 = makeTeapotSurface(glm::dmat4(1.0), 2.0f, 32).meshGap;
    EXPECT_NEAR(g16 / g32, 4.0, 0.4);
    // And it scales with the modelview.
    EXPECT_NEAR(makeTeapotSurface(glm::scale(glm::dmat4(1.0), dvec3(3.0)), 2.0f, 32).meshGap / g32, 3.0, 1e-12);
    std::printf("mesh gap bound at size 2: level 16 %.3g, level 32 %.3g\n", g16, g32);
    // Against the chord's sag measured densely on the body (patch 8, level 32, size 2).
    const auto& net = scenes::teapotControlNet(8);
    double sag = 0.0;
    for (int i = 0; i < 32; ++i) {
        for (int j = 0; j < 32; ++j) {
            const dvec3 a = scenes::evaluatePatch(net, j / 32.0, i / 32.0).position;
            const dvec3 b = scenes::evaluatePatch(net, (j + 1) / 32.0, i / 32.0).position;
            const auto mid = scenes::evaluatePatch(net, (j + 0.5) / 32.0, i / 32.0);
            const dvec3 n = glm::normalize(glm::cross(mid.du, mid.dv));
            sag = std::max(sag, std::abs(glm::dot(0.5 * (a + b) - mid.position, n)));
        }
    }
    EXPECT_GT(g32, sag);
}

}  // namespace
}  // namespace shadecheck::raytrace
