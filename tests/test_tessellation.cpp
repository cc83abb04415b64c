// Tests of the sphere and cube tessellation: counts, exact positions, normals, winding, closure, volume.
#include "scenes/tessellation.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <numbers>
#include <stdexcept>
#include <utility>
#include <vector>

#include <glm/glm.hpp>
#include <gtest/gtest.h>

namespace shadecheck::scenes {
namespace {

const glm::vec3 center(1.5f, -2.0f, 0.25f);
constexpr float radius = 2.5f;

glm::dvec3 at(const Mesh& mesh, unsigned index) { return glm::dvec3(mesh.positions[index]); }

// (p1 - p0) x (p2 - p0): outward for a counter-clockwise triangle, twice its area long.
glm::dvec3 geometricNormal(const Mesh& mesh, const glm::uvec3& t) {
    return glm::cross(at(mesh, t[1]) - at(mesh, t[0]), at(mesh, t[2]) - at(mesh, t[0]));
}

// Divergence theorem: the volume of a closed, outward-oriented mesh is the sum of the
// signed volumes of the tetrahedra (o, p0, p1, p2), 1/6 (p0 - o) . ((p1 - o) x (p2 - o)),
// whatever the point o.
double signedVolume(const Mesh& mesh, glm::dvec3 o) {
    double sum = 0.0;
    for (const glm::uvec3& t : mesh.triangles)
        sum += glm::dot(at(mesh, t[0]) - o, glm::cross(at(mesh, t[1]) - o, at(mesh, t[2]) - o));
    return sum / 6.0;
}

class SphereLevel : public ::testing::TestWithParam<int> {};

TEST_P(SphereLevel, TriangleCountIsEightNTimesTwoNMinusOne) {
    const int n = GetParam();
    const auto expected = static_cast<std::size_t>(8 * n * (2 * n - 1));
    EXPECT_EQ(sphereTriangleCount(n), expected);
    const Mesh mesh = tessellateSphere(center, radius, n);
    EXPECT_EQ(mesh.triangleCount(), expected);
    EXPECT_EQ(mesh.positions.size(), static_cast<std::size_t>(2 + 4 * n * (2 * n - 1)));
    EXPECT_EQ(mesh.normals.size(), mesh.positions.size());
}

TEST_P(SphereLevel, PositionsLieOnTheSphereAndNormalsAreRadial) {
    const Mesh mesh = tessellateSphere(center, radius, GetParam());
    // Each coordinate is rounded once to float: |error| <= ulp(4)/2 = 2.4e-7 per axis.
    constexpr double positionTolerance = 1e-6;
    constexpr double normalTolerance = 1e-6;
    for (std::size_t i = 0; i < mesh.positions.size(); ++i) {
        const glm::dvec3 offset = at(mesh, static_cast<unsigned>(i)) - glm::dvec3(center);
        const glm::dvec3 normal(mesh.normals[i]);
        ASSERT_NEAR(glm::length(offset), radius, positionTolerance) << "vertex " << i;
        ASSERT_NEAR(glm::length(normal), 1.0, normalTolerance) << "vertex " << i;
        ASSERT_LT(glm::length(normal - glm::normalize(offset)), normalTolerance) << "vertex " << i;
    }
}

TEST_P(SphereLevel, TrianglesAreCounterClockwiseFromOutsideAndNotDegenerate) {
    const int n = GetParam();
    const Mesh mesh = tessellateSphere(center, radius, n);
    // The smallest triangles touch the poles: base ~ r (pi/2n)^2, height ~ r pi/2n, so
    // area ~ r^2 (pi/2n)^3 / 2; a tenth of that is a generous floor.
    const double step = std::numbers::pi / (2.0 * n);
    const double minimumArea = 0.1 * 0.5 * radius * radius * step * step * step;
    for (std::size_t k = 0; k < mesh.triangles.size(); ++k) {
        const glm::uvec3& t = mesh.triangles[k];
        const glm::dvec3 centroid = (at(mesh, t[0]) + at(mesh, t[1]) + at(mesh, t[2])) / 3.0;
        const glm::dvec3 normal = geometricNormal(mesh, t);
        ASSERT_GT(glm::dot(normal, centroid - glm::dvec3(center)), 0.0) << "triangle " << k;
        ASSERT_GT(0.5 * glm::length(normal), minimumArea) << "triangle " << k;
    }
}

TEST_P(SphereLevel, MeshIsClosedWithConsistentWinding) {
    const Mesh mesh = tessellateSphere(center, radius, GetParam());
    // Closed and consistently oriented: every directed edge occurs once and its reverse
    // once (in the neighbouring triangle).
    std::map<std::pair<unsigned, unsigned>, int> directed;
    for (const glm::uvec3& t : mesh.triangles)
        for (int k = 0; k < 3; ++k) ++directed[{t[k], t[(k + 1) % 3]}];
    for (const auto& [edge, count] : directed) {
        ASSERT_EQ(count, 1) << "edge " << edge.first << "-" << edge.second;
        ASSERT_EQ(directed.count({edge.second, edge.first}), 1u) << "edge " << edge.first << "-" << edge.second;
    }
    std::vector<bool> used(mesh.positions.size(), false);
    for (const glm::uvec3& t : mesh.triangles) used[t[0]] = used[t[1]] = used[t[2]] = true;
    EXPECT_EQ(std::count(used.begin(), used.end(), false), 0);
}

INSTANTIATE_TEST_SUITE_P(Levels, SphereLevel, ::testing::Range(1, 21));

TEST(Sphere, DefaultLevelGivesAbout2kTriangles) {
    EXPECT_EQ(defaultTessellationLevel, 12);
    EXPECT_EQ(sphereTriangleCount(defaultTessellationLevel), 2208u);
}

TEST(Sphere, PolesAreOnTheZAxis) {
    const Mesh mesh = tessellateSphere(center, radius, 3);
    EXPECT_EQ(mesh.positions.front(), center + glm::vec3(0.0f, 0.0f, radius));
    EXPECT_EQ(mesh.positions.back(), center - glm::vec3(0.0f, 0.0f, radius));
    EXPECT_EQ(mesh.normals.front(), glm::vec3(0.0f, 0.0f, 1.0f));
    EXPECT_EQ(mesh.normals.back(), glm::vec3(0.0f, 0.0f, -1.0f));
}

TEST(Sphere, VolumeApproachesTheBallFromBelow) {
    const double ball = 4.0 / 3.0 * std::numbers::pi * radius * radius * radius;
    // Level 1 is the octahedron with vertices at distance r: volume 4/3 r^3.
    EXPECT_NEAR(signedVolume(tessellateSphere(center, radius, 1), glm::dvec3(center)),
                4.0 / 3.0 * radius * radius * radius, 1e-5);
    double previous = 0.0;
    for (int n = 1; n <= 20; ++n) {
        const Mesh mesh = tessellateSphere(center, radius, n);
        const double volume = signedVolume(mesh, glm::dvec3(center));
        // Inscribed: each tetrahedron (center, p0, p1, p2) lies inside the ball.
        EXPECT_LT(volume, ball) << "level " << n;
        EXPECT_GT(volume, previous) << "level " << n;
        // Closed: the same volume from any origin.
        EXPECT_NEAR(signedVolume(mesh, glm::dvec3(0.0)), volume, 1e-9 * ball) << "level " << n;
        // The relative error shrinks as h^2, h = pi/(2n) the angle of an edge: a cap cut
        // off by a triangle of circumradius rho holds (rho^2 - s^2) / 2r over each point
        // at distance s from the circumcentre; for the equator's right triangles
        // (rho = r h / sqrt 2) that averages to r h^2 / 6 of depth, a relative volume
        // loss of h^2 / 2. Cells nearer the poles are narrower, so h^2 / 2 bounds it
        // (measured: 0.416 h^2 from level 8 on).
        const double step = std::numbers::pi / (2.0 * n);
        EXPECT_LT((ball - volume) / ball, step * step / 2.0) << "level " << n;
        previous = volume;
    }
}

TEST(Sphere, MaximumLevelStillHasNoDegenerateTriangles) {
    const Mesh mesh = tessellateSphere(glm::vec3(0.0f), 1.0f, maxTessellationLevel);
    ASSERT_EQ(mesh.triangleCount(), sphereTriangleCount(maxTessellationLevel));
    EXPECT_EQ(mesh.triangleCount(), 4190208u);  // 8 * 512 * 1023
    std::size_t flat = 0;
    for (const glm::uvec3& t : mesh.triangles)
        if (!(glm::dot(geometricNormal(mesh, t), at(mesh, t[0]) + at(mesh, t[1]) + at(mesh, t[2])) > 0.0)) ++flat;
    EXPECT_EQ(flat, 0u);
}

TEST(Sphere, RejectsBadArguments) {
    const float inf = std::numeric_limits<float>::infinity();
    const float nan = std::numeric_limits<float>::quiet_NaN();
    for (int level : {0, -1, maxTessellationLevel + 1})
        EXPECT_THROW(tessellateSphere(center, radius, level), std::invalid_argument) << level;
    for (int level : {0, -3, maxTessellationLevel + 1})
        EXPECT_THROW(sphereTriangleCount(level), std::invalid_argument) << level;
    for (float r : {0.0f, -1.0f, inf, nan}) EXPECT_THROW(tessellateSphere(center, r, 4), std::invalid_argument) << r;
    EXPECT_THROW(tessellateSphere(glm::vec3(nan, 0.0f, 0.0f), 1.0f, 4), std::invalid_argument);
    EXPECT_THROW(tessellateSphere(glm::vec3(0.0f, inf, 0.0f), 1.0f, 4), std::invalid_argument);
    EXPECT_NO_THROW(tessellateSphere(center, radius, 1));
}

TEST(Cube, HasTwelveTrianglesOnTwentyFourVertices) {
    const Mesh mesh = tessellateCube(3.0f);
    EXPECT_EQ(mesh.triangleCount(), 12u);
    EXPECT_EQ(mesh.positions.size(), 24u);
    EXPECT_EQ(mesh.normals.size(), 24u);
}

TEST(Cube, FillsMinusHalfToHalfSizeOnEveryAxis) {
    const float size = 3.0f;
    const Mesh mesh = tessellateCube(size);
    for (const glm::vec3& p : mesh.positions)
        for (int axis = 0; axis < 3; ++axis) ASSERT_EQ(std::abs(p[axis]), 0.5f * size) << "axis " << axis;
    glm::vec3 lowest(std::numeric_limits<float>::max()), highest(-std::numeric_limits<float>::max());
    for (const glm::vec3& p : mesh.positions) {
        lowest = glm::min(lowest, p);
        highest = glm::max(highest, p);
    }
    EXPECT_EQ(lowest, glm::vec3(-1.5f));
    EXPECT_EQ(highest, glm::vec3(1.5f));
}

TEST(Cube, FacesHaveOutwardAxisNormalsAndCounterClockwiseWinding) {
    const float size = 3.0f;
    const Mesh mesh = tessellateCube(size);
    std::map<std::pair<int, int>, int> trianglesPerFace;  // (axis, sign) -> count
    for (const glm::uvec3& t : mesh.triangles) {
        const glm::vec3 normal = mesh.normals[t[0]];
        ASSERT_EQ(mesh.normals[t[1]], normal);
        ASSERT_EQ(mesh.normals[t[2]], normal);
        int axis = -1;
        for (int a = 0; a < 3; ++a)
            if (normal[a] != 0.0f) axis = a;
        ASSERT_GE(axis, 0);
        ASSERT_EQ(std::abs(normal[axis]), 1.0f);
        ASSERT_EQ(normal[(axis + 1) % 3], 0.0f);
        ASSERT_EQ(normal[(axis + 2) % 3], 0.0f);
        ++trianglesPerFace[{axis, normal[axis] > 0.0f ? 1 : -1}];
        // The geometric normal of the winding is the vertex normal (so CCW from
        // outside) and the triangle lies in the face plane n . p = size / 2 (outward).
        const glm::dvec3 geometric = glm::normalize(geometricNormal(mesh, t));
        EXPECT_NEAR(glm::length(geometric - glm::dvec3(normal)), 0.0, 1e-12);
        for (int k = 0; k < 3; ++k) EXPECT_EQ(glm::dot(mesh.positions[t[k]], normal), 0.5f * size);
    }
    EXPECT_EQ(trianglesPerFace.size(), 6u);
    for (const auto& [face, count] : trianglesPerFace) EXPECT_EQ(count, 2) << face.first << " " << face.second;
}

TEST(Cube, VolumeIsSizeCubed) {
    const Mesh mesh = tessellateCube(3.0f);
    EXPECT_NEAR(signedVolume(mesh, glm::dvec3(0.0)), 27.0, 1e-12);
    EXPECT_NEAR(signedVolume(mesh, glm::dvec3(5.0, -1.0, 2.0)), 27.0, 1e-9);
}

TEST(Cube, RejectsSizesThatAreNotPositiveAndFinite) {
    for (float size : {0.0f, -2.0f, std::numeric_limits<float>::infinity(), std::numeric_limits<float>::quiet_NaN()})
        EXPECT_THROW(tessellateCube(size), std::invalid_argument) << size;
    try {
        tessellateCube(-2.0f);
    } catch (const std::invalid_argument& error) {
        EXPECT_STREQ(error.what(), "cube size must be positive and finite, got -2");
    }
}

TEST(TessellationLevel, LimitsAreInclusive) {
    EXPECT_NO_THROW(checkTessellationLevel(1));
    EXPECT_NO_THROW(checkTessellationLevel(maxTessellationLevel));
    EXPECT_THROW(checkTessellationLevel(0), std::invalid_argument);
    EXPECT_THROW(checkTessellationLevel(maxTessellationLevel + 1), std::invalid_argument);
    try {
        checkTessellationLevel(0);
    } catch (const std::invalid_argument& error) {
        EXPECT_STREQ(error.what(), "tessellation level 0 is outside [1, 512]");
    }
}

}  // namespace
}  // namespace shadecheck::scenes
