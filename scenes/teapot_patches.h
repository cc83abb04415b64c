// The Utah teapot as a surface: Newell's 32 bicubic Bezier patches, their frame, their seams.
#pragma once

#include <optional>

#include <glm/glm.hpp>

#include "scenes/bezier_patch.h"

namespace shadecheck::scenes {

// The patches in Newell's order: 0-3 rim, 4-11 body, 12-15 handle, 16-19 spout,
// 20-23 knob, 24-27 lid, 28-31 bottom. The knob's and the bottom's row 0 (v = 0) is
// one point repeated: the knob's top, the bottom's centre.
inline constexpr int teapotPatchCount = 32;

// Patch p's control net in Newell's frame: z up, bottom at z = 0, knob top at z = 3.15,
// spout towards +x. Throws std::out_of_range for p outside 0..31.
const ControlNet& teapotControlNet(int patch);

// glutSolidTeapot(size)'s map from Newell's frame to the teapot's (teapot.h: y up,
// bottom at y = -0.75 size): p' = R (size/2) (p - (0, 0, 1.5)) with R (x, y, z) =
// (x, z, -y); normals only rotate. The point map is the one the tessellation applies,
// operation for operation; the matrix is the same map as a 4x4 affine transform.
glm::dvec3 newellToTeapotPoint(glm::dvec3 p, double size);
glm::dvec3 newellToTeapotNormal(glm::dvec3 n);
glm::dmat4 newellToTeapot(double size);

// Where in the patches a point of tessellateTeapot(size, level)'s triangle primID lies,
// given Embree's barycentrics (b1, b2) of it (P = (1-b1-b2) p0 + b1 p1 + b2 p2): the
// same weights applied to the corners' (u, v). On the patch (u, v) in [0, 1]^2.
// Throws std::out_of_range for a primID beyond the mesh, std::invalid_argument for a bad level.
struct PatchCoordinates {
    int patch = 0;
    double u = 0.0;
    double v = 0.0;
};
PatchCoordinates teapotPatchCoordinates(int level, unsigned primID, double b1, double b2);

// A patch's four boundary edges: v = 0 (row 0 of the net), v = 1 (row 3), u = 0
// (column 0), u = 1 (column 3).
enum class PatchEdge { v0, v1, u0, u1 };

// The patch that continues the surface across an edge: its edge with the same four
// control points, in the same order along the edge or reversed (then the along-edge
// parameter s becomes 1 - s). None for an open edge (the rim's inner edge, the lid's
// rim, the spout's and the handle's ends) and for an edge collapsed to a point.
struct PatchNeighbour {
    int patch = 0;
    PatchEdge edge = PatchEdge::v0;
    bool reversed = false;
};
std::optional<PatchNeighbour> teapotNeighbour(int patch, PatchEdge edge);

}  // namespace shadecheck::scenes
