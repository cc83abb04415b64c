// Tests of the Utah teapot tessellation: counts, glutSolidTeapot's extents, normals, seams, orientation.
#include "scenes/teapot.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <map>
#include <numeric>
#include <set>
#include <stdexcept>
#include <utility>
#include <vector>

#include <glm/glm.hpp>
#include <gtest/gtest.h>

#include "scenes/tessellation.h"

namespace shadecheck::scenes {
namespace {

constexpr float size = 2.0f;  // not 1, so that a missing scale shows
constexpr int patchCount = 32;

glm::dvec3 at(const Mesh& mesh, unsigned index) { return glm::dvec3(mesh.positions[index]); }

glm::dvec3 geometricNormal(const Mesh& mesh, const glm::uvec3& t) {
    return glm::cross(at(mesh, t[1]) - at(mesh, t[0]), at(mesh, t[2]) - at(mesh, t[0]));
}

// Zero area to float precision: the collapsed patch edges give exactly repeated points.
bool degenerate(const Mesh& mesh, const glm::uvec3& t) {
    return 0.5 * glm::length(geometricNormal(mesh, t)) < 1e-10 * size * size;
}

double signedVolume(const Mesh& mesh) {
    double sum = 0.0;
    for (const glm::uvec3& t : mesh.triangles)
        sum += glm::dot(at(mesh, t[0]), glm::cross(at(mesh, t[1]), at(mesh, t[2])));
    return sum / 6.0;
}

// Neighbouring patches repeat their common boundary vertices: positions that agree to
// 1e-5 size (float rounding of two different Bezier evaluations is ~1e-7 size) are one
// point. Returns, for every vertex, the lowest index at the same point.
std::vector<unsigned> weld(const Mesh& mesh) {
    const double tolerance = 1e-5 * size;
    std::vector<unsigned> id(mesh.positions.size());
    for (unsigned i = 0; i < id.size(); ++i) {
        id[i] = i;
        for (unsigned j = 0; j < i; ++j) {
            if (id[j] == j && glm::length(at(mesh, i) - at(mesh, j)) < tolerance) {
                id[i] = j;
                break;
            }
        }
    }
    return id;
}

// The welded surface: directed edges between welded vertices (degenerate triangles,
// which have two corners at one point, left out), its boundary, and its parts: sets of
// triangles connected through shared edges.
struct Topology {
    std::vector<unsigned> id;
    std::map<std::pair<unsigned, unsigned>, int> directed;
    std::set<unsigned> boundaryVertices;  // welded ids
    std::size_t boundaryEdges = 0;
    std::map<unsigned, std::set<unsigned>> parts;  // representative triangle -> vertices

    explicit Topology(const Mesh& mesh) : id(weld(mesh)) {
        std::vector<unsigned> group(mesh.triangles.size());
        std::iota(group.begin(), group.end(), 0u);
        auto root = [&](unsigned t) {
            while (group[t] != t) t = group[t] = group[group[t]];
            return t;
        };
        std::map<std::pair<unsigned, unsigned>, unsigned> firstTriangleOnEdge;  // undirected
        std::vector<unsigned> kept;
        for (unsigned k = 0; k < mesh.triangles.size(); ++k) {
            const glm::uvec3& t = mesh.triangles[k];
            const std::array<unsigned, 3> w{id[t[0]], id[t[1]], id[t[2]]};
            if (w[0] == w[1] || w[1] == w[2] || w[2] == w[0]) continue;
            kept.push_back(k);
            for (int c = 0; c < 3; ++c) {
                const unsigned a = w[c], b = w[(c + 1) % 3];
                ++directed[{a, b}];
                const auto [entry, added] = firstTriangleOnEdge.try_emplace({std::min(a, b), std::max(a, b)}, k);
                if (!added) group[root(k)] = root(entry->second);
            }
        }
        for (const auto& [edge, count] : directed) {
            if (directed.count({edge.second, edge.first}) == 0) {
                ++boundaryEdges;
                boundaryVertices.insert(edge.first);
                boundaryVertices.insert(edge.second);
            }
        }
        for (unsigned k : kept)
            for (int c = 0; c < 3; ++c) parts[root(k)].insert(mesh.triangles[k][c]);
    }
};

TEST(TeapotCount, IsSixtyFourNSquared) {
    EXPECT_EQ(teapotTriangleCount(defaultTessellationLevel), 9216u);
    for (int n = 1; n <= 16; ++n) {
        const Mesh mesh = tessellateTeapot(size, n);
        const auto expected = static_cast<std::size_t>(64 * n * n);
        EXPECT_EQ(teapotTriangleCount(n), expected) << "level " << n;
        EXPECT_EQ(mesh.triangleCount(), expected) << "level " << n;
        EXPECT_EQ(mesh.positions.size(), static_cast<std::size_t>(patchCount * (n + 1) * (n + 1))) << "level " << n;
        EXPECT_EQ(mesh.normals.size(), mesh.positions.size()) << "level " << n;
        for (const glm::uvec3& t : mesh.triangles)
            ASSERT_TRUE(t[0] < mesh.positions.size() && t[1] < mesh.positions.size() && t[2] < mesh.positions.size());
    }
}

TEST(TeapotCount, ZeroAreaTrianglesAreTheEightNAtTheKnobTopAndTheBottomCentre) {
    const glm::vec3 knobTop(0.0f, 0.825f * size, 0.0f), bottomCentre(0.0f, -0.75f * size, 0.0f);
    for (int n = 1; n <= 16; ++n) {
        const Mesh mesh = tessellateTeapot(size, n);
        std::size_t zeroArea = 0, atCollapsedEdges = 0;
        for (const glm::uvec3& t : mesh.triangles) {
            if (!degenerate(mesh, t)) continue;
            ++zeroArea;
            for (int k = 0; k < 3; ++k) {
                const glm::vec3 p = mesh.positions[t[k]];
                if (glm::length(p - knobTop) < 1e-6f || glm::length(p - bottomCentre) < 1e-6f) {
                    ++atCollapsedEdges;
                    break;
                }
            }
        }
        // Level 1 adds the spout tip's two patches, whose four corners lie on one line.
        EXPECT_EQ(zeroArea, static_cast<std::size_t>(n == 1 ? 12 : 8 * n)) << "level " << n;
        EXPECT_EQ(atCollapsedEdges, static_cast<std::size_t>(8 * n)) << "level " << n;
    }
}

TEST(TeapotShape, BoundsAreThoseOfGlutSolidTeapot) {
    // glutSolidTeapot(s) maps Newell's z in [0, 3.15] to y = s/2 (z - 1.5): [-0.75 s,
    // 0.825 s], reached at the bottom centre and the knob top, both grid points. The
    // handle's outer edge (x = -3 in the data) and the body's widest circle (radius 2)
    // are patch boundaries, so x = -1.5 s and z = +-s exactly. The spout tip's furthest
    // point lies inside a patch, at x = 1.71703 s (level 64); coarse grids fall short.
    for (int n : {4, 12, 24}) {
        const Mesh mesh = tessellateTeapot(size, n);
        glm::vec3 lowest(std::numeric_limits<float>::max()), highest(-std::numeric_limits<float>::max());
        for (const glm::vec3& p : mesh.positions) {
            lowest = glm::min(lowest, p);
            highest = glm::max(highest, p);
        }
        const float tolerance = 1e-6f * size;
        EXPECT_NEAR(lowest.y, -0.75f * size, tolerance) << "level " << n;
        EXPECT_NEAR(highest.y, 0.825f * size, tolerance) << "level " << n;
        EXPECT_NEAR(lowest.x, -1.5f * size, tolerance) << "level " << n;
        EXPECT_NEAR(lowest.z, -1.0f * size, tolerance) << "level " << n;
        EXPECT_NEAR(highest.z, 1.0f * size, tolerance) << "level " << n;
        EXPECT_LE(highest.x, 1.71703f * size + tolerance) << "level " << n;
        EXPECT_GT(highest.x, 1.714f * size) << "level " << n;
    }
}

TEST(TeapotShape, IsMirrorSymmetricAboutTheSpoutHandlePlane) {
    // Newell's data is symmetric in y, which glutSolidTeapot turns into -z: a typo in a
    // control point breaks this.
    const Mesh mesh = tessellateTeapot(size, 6);
    for (std::size_t i = 0; i < mesh.positions.size(); ++i) {
        const glm::dvec3 mirrored = at(mesh, static_cast<unsigned>(i)) * glm::dvec3(1, 1, -1);
        const glm::dvec3 mirroredNormal = glm::dvec3(mesh.normals[i]) * glm::dvec3(1, 1, -1);
        bool found = false;
        for (std::size_t j = 0; j < mesh.positions.size() && !found; ++j)
            found = glm::length(at(mesh, static_cast<unsigned>(j)) - mirrored) < 1e-5 * size &&
                    glm::length(glm::dvec3(mesh.normals[j]) - mirroredNormal) < 1e-5;
        ASSERT_TRUE(found) << "vertex " << i << " at " << mirrored.x << " " << mirrored.y << " " << -mirrored.z;
    }
}

TEST(TeapotShape, RimBodyLidAndBottomAreFourQuarterTurns) {
    // The surfaces of revolution come as four patches, each the previous one turned a
    // quarter turn about the vertical axis: clockwise seen from above, (x, z) -> (-z, x),
    // for the rim, body, knob and lid, and the other way, (x, z) -> (z, -x), for the
    // bottom. This catches typos in control points on the mirror plane too.
    const int n = 4;
    const std::size_t perPatch = (n + 1) * (n + 1);
    const Mesh mesh = tessellateTeapot(size, n);
    for (int first : {0, 4, 8, 20, 24, 28}) {
        auto turn = [first](glm::vec3 p) {
            return first == 28 ? glm::vec3(p.z, p.y, -p.x) : glm::vec3(-p.z, p.y, p.x);
        };
        for (int patch = first + 1; patch < first + 4; ++patch) {
            for (std::size_t k = 0; k < perPatch; ++k) {
                const std::size_t from = (patch - 1) * perPatch + k, to = patch * perPatch + k;
                const glm::vec3 p = turn(mesh.positions[from]), normal = turn(mesh.normals[from]);
                ASSERT_LT(glm::length(mesh.positions[to] - p), 1e-5f * size) << "patch " << patch << " vertex " << k;
                ASSERT_LT(glm::length(mesh.normals[to] - normal), 1e-5f) << "patch " << patch << " vertex " << k;
            }
        }
    }
}

TEST(TeapotNormals, AreFiniteAndUnitEverywhere) {
    for (int n : {1, 2, 3, 12, 40}) {
        const Mesh mesh = tessellateTeapot(size, n);
        for (std::size_t i = 0; i < mesh.positions.size(); ++i) {
            const glm::vec3 p = mesh.positions[i], normal = mesh.normals[i];
            ASSERT_TRUE(std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z)) << "vertex " << i;
            ASSERT_TRUE(std::isfinite(normal.x) && std::isfinite(normal.y) && std::isfinite(normal.z))
                << "vertex " << i;
            ASSERT_NEAR(glm::length(normal), 1.0f, 1e-6f) << "level " << n << " vertex " << i;
        }
    }
}

TEST(TeapotNormals, AgreeWithTheTrianglesTheyBelongTo) {
    // The analytic normal at each corner and the winding's normal must point to the same
    // side. Coarse grids cut across the handle's and spout's tight bends, where a flat
    // triangle can tilt past 90 degrees from a corner's normal (level 4: 4 of 992); from
    // level 8 on none do.
    for (int n : {4, 8, 12, 24}) {
        const Mesh mesh = tessellateTeapot(size, n);
        std::size_t checked = 0, agreeing = 0;
        for (const glm::uvec3& t : mesh.triangles) {
            if (degenerate(mesh, t)) continue;
            const glm::dvec3 g = geometricNormal(mesh, t);
            ++checked;
            agreeing += glm::dot(g, glm::dvec3(mesh.normals[t[0]])) > 0.0 &&
                        glm::dot(g, glm::dvec3(mesh.normals[t[1]])) > 0.0 &&
                        glm::dot(g, glm::dvec3(mesh.normals[t[2]])) > 0.0;
        }
        EXPECT_GT(static_cast<double>(agreeing) / static_cast<double>(checked), 0.99) << "level " << n;
        if (n >= 8) {
            EXPECT_EQ(agreeing, checked) << "level " << n;
        }
    }
}

TEST(TeapotNormals, AreAnalyticAtLandmarks) {
    // Points whose outward normal is known from the data: the knob top and the bottom
    // centre (collapsed patch edges, so limit normals), the body's widest circle (its
    // tangent is vertical there) towards the spout and towards -z, and the handle's outer
    // edge (x = -3, z = 1.8 in the data, where the handle runs vertically).
    struct Landmark {
        const char* name;
        glm::vec3 position;  // in units of size
        glm::vec3 normal;
    };
    const Landmark landmarks[] = {
        {"knob top", {0.0f, 0.825f, 0.0f}, {0.0f, 1.0f, 0.0f}},
        {"bottom centre", {0.0f, -0.75f, 0.0f}, {0.0f, -1.0f, 0.0f}},
        {"widest point, spout side", {1.0f, -0.3f, 0.0f}, {1.0f, 0.0f, 0.0f}},
        {"widest point, -z side", {0.0f, -0.3f, -1.0f}, {0.0f, 0.0f, -1.0f}},
        {"handle's outer edge", {-1.5f, 0.15f, 0.0f}, {-1.0f, 0.0f, 0.0f}},
    };
    const Mesh mesh = tessellateTeapot(size, 8);
    for (const Landmark& landmark : landmarks) {
        int found = 0;
        for (std::size_t i = 0; i < mesh.positions.size(); ++i) {
            if (glm::length(mesh.positions[i] - size * landmark.position) > 1e-5f * size) continue;
            ++found;
            EXPECT_LT(glm::length(mesh.normals[i] - landmark.normal), 1e-5f) << landmark.name << ", vertex " << i;
        }
        EXPECT_GE(found, 2) << landmark.name;  // each lies on a patch boundary
    }
}

TEST(TeapotSeams, NeighbouringPatchesShareTheirBoundaryVertices) {
    // Every boundary vertex of a patch has a twin in another patch within 1e-5 size,
    // except along the surface's open edges (Newell's teapot is not closed): the rim's
    // inner edge, the handle's and the spout's two ends, and the lid's edge.
    constexpr unsigned n = 6;
    constexpr unsigned side = n + 1, perPatch = side * side;
    const Mesh mesh = tessellateTeapot(size, n);
    std::vector<bool> twinned(mesh.positions.size(), false);
    for (unsigned i = 0; i < mesh.positions.size(); ++i)
        for (unsigned j = (i / perPatch + 1) * perPatch; j < mesh.positions.size(); ++j)
            if (glm::length(at(mesh, i) - at(mesh, j)) < 1e-5 * size) twinned[i] = twinned[j] = true;

    enum Edge { firstRow, lastRow, firstColumn, lastColumn };  // v = 0, v = 1, u = 0, u = 1
    const std::set<std::pair<int, Edge>> open = {
        {0, firstRow},   {1, firstRow},   {2, firstRow},   {3, firstRow},    // rim, inner edge
        {12, firstRow},  {13, firstRow},  {14, lastRow},   {15, lastRow},    // handle, both ends
        {16, firstRow},  {17, firstRow},  {18, lastRow},   {19, lastRow},    // spout, base and tip
        {24, lastRow},   {25, lastRow},   {26, lastRow},   {27, lastRow},    // lid, outer edge
    };
    for (int patch = 0; patch < patchCount; ++patch) {
        for (Edge edge : {firstRow, lastRow, firstColumn, lastColumn}) {
            int twins = 0, inner = 0;  // inner: twinned vertices other than the two corners
            for (unsigned k = 0; k <= n; ++k) {
                const unsigned i = edge == firstRow ? 0 : edge == lastRow ? n : k;
                const unsigned j = edge == firstColumn ? 0 : edge == lastColumn ? n : k;
                const bool twin = twinned[patch * perPatch + i * side + j];
                twins += twin;
                inner += twin && k != 0 && k != n;
            }
            if (open.count({patch, edge}))
                EXPECT_EQ(inner, 0) << "patch " << patch << " edge " << edge << " should be open";
            else
                EXPECT_EQ(twins, static_cast<int>(n + 1)) << "patch " << patch << " edge " << edge << " has a gap";
        }
    }
}

TEST(TeapotOrientation, AllPatchesWindTheSameWayAcrossTheirSeams) {
    // Welded, each directed edge occurs once: a patch wound against its neighbour would
    // run their common edge in the same direction. The open edges (16 of n segments:
    // 4n rim, 4n lid, 2n each for the two spout ends and the two handle ends) are the
    // only boundary, and the surface falls into four parts: rim + body + bottom, knob +
    // lid, handle, spout.
    for (int n : {2, 5}) {
        const Mesh mesh = tessellateTeapot(size, n);
        const Topology topology(mesh);
        for (const auto& [edge, count] : topology.directed)
            ASSERT_EQ(count, 1) << "level " << n << ": edge " << edge.first << "-" << edge.second;
        EXPECT_EQ(topology.boundaryEdges, static_cast<std::size_t>(16 * n)) << "level " << n;
        EXPECT_EQ(topology.parts.size(), 4u) << "level " << n;
    }
}

TEST(TeapotOrientation, EveryPartFacesOutwardAtItsExtremePoints) {
    // Where a part reaches furthest in a direction d away from its open edges, the
    // outward normal is d. Together with the consistent winding above, this shows every
    // patch faces outward (a part wound inside out would have normal -d there).
    const Mesh mesh = tessellateTeapot(size, 8);
    const Topology topology(mesh);
    ASSERT_EQ(topology.parts.size(), 4u);
    for (const auto& [part, vertices] : topology.parts) {
        int checks = 0;
        for (int axis = 0; axis < 3; ++axis) {
            for (float sign : {1.0f, -1.0f}) {
                glm::vec3 d(0.0f);
                d[axis] = sign;
                unsigned extreme = *vertices.begin();
                for (unsigned v : vertices)
                    if (glm::dot(mesh.positions[v], d) > glm::dot(mesh.positions[extreme], d)) extreme = v;
                if (topology.boundaryVertices.count(topology.id[extreme])) continue;
                ++checks;
                // The sign is the point; the grid's vertex nearest to the true extreme
                // can tilt some 30 degrees from d on the spout's tight lip (level 8).
                EXPECT_GT(glm::dot(mesh.normals[extreme], d), 0.0f)
                    << "part of triangle " << part << ", direction " << d.x << " " << d.y << " " << d.z;
            }
        }
        // Many extremes lie on open edges (the lid's rim, the spout's and handle's ends),
        // but each part has some inside: 5 for the body, 2 for the spout, 1 for the
        // handle (-x) and the lid (+y) at level 8.
        EXPECT_GE(checks, 1) << "part of triangle " << part;
    }
}

TEST(TeapotOrientation, SignedVolumeIsPositiveAndScalesWithSizeCubed) {
    // The surface is open, so the divergence-theorem sum depends on its origin; about
    // the centre of the body (the origin of glutSolidTeapot's frame) it is positive for
    // an outward surface and converges as the level grows.
    double previousChange = std::numeric_limits<double>::max(), previous = 0.0;
    for (int n : {3, 6, 12, 24}) {
        const double volume = signedVolume(tessellateTeapot(size, n));
        EXPECT_GT(volume, 0.0) << "level " << n;
        if (previous > 0.0) {
            EXPECT_LT(std::abs(volume - previous), previousChange) << "level " << n;
            previousChange = std::abs(volume - previous);
        }
        previous = volume;
    }
    EXPECT_NEAR(signedVolume(tessellateTeapot(1.0f, 12)) * size * size * size,
                signedVolume(tessellateTeapot(size, 12)), 1e-5 * previous);
}

TEST(TeapotArguments, BadLevelsAndSizesThrow) {
    for (int level : {0, -2, maxTessellationLevel + 1}) {
        EXPECT_THROW(tessellateTeapot(size, level), std::invalid_argument) << level;
        EXPECT_THROW(teapotTriangleCount(level), std::invalid_argument) << level;
    }
    for (float s : {0.0f, -1.0f, std::numeric_limits<float>::infinity(), std::numeric_limits<float>::quiet_NaN()})
        EXPECT_THROW(tessellateTeapot(s, 4), std::invalid_argument) << s;
}

}  // namespace
}  // namespace shadecheck::scenes
