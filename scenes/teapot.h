// The Utah teapot: Newell's 32 bicubic Bezier patches, tessellated as glutSolidTeapot.
// (The patches themselves, for tracing the true surface: scenes/teapot_patches.h.)
#pragma once

#include <cstddef>

#include "scenes/mesh.h"

namespace shadecheck::scenes {

// Triangles of tessellateTeapot(size, n): 32 patches, each an n x n grid of quads split
// into two triangles, so 64 n^2 (9216 at the default level 12). 8n of them have zero
// area: the knob's top (4 patches) and the bottom's centre (4 patches) are patch edges
// collapsed to one point, and in each of the n quads along such an edge one of the two
// triangles has two corners at that point (96 at level 12). Their vertices still carry
// the surface's limit normal (+y at the knob, -y at the bottom), never NaN. Level 1 has
// 4 more: the spout tip's two patches, whose four corners lie on one line.
// Throws std::invalid_argument for a bad level.
std::size_t teapotTriangleCount(int level);

// The teapot of glutSolidTeapot(size): +y up, from y = -0.75 size (bottom) to
// y = 0.825 size (knob), spout towards +x (tip at x = 1.717 size), handle towards -x
// (x = -1.5 size), z in [-size, size]. Positions and unit normals come from the Bezier
// surface itself; triangles are counter-clockwise seen from outside.
// Layout: the patches in Newell's order (0-3 rim, 4-11 body, 12-15 handle, 16-19 spout,
// 20-23 knob, 24-27 lid, 28-31 bottom), each with its own (n+1)^2 vertices: vertex
// (i, j) of patch p, at v = i/n, u = j/n, is p (n+1)^2 + i (n+1) + j. Neighbouring
// patches repeat their common boundary vertices (same positions to float precision), so
// there are seams but no cracks. As in Newell's data the surface is not closed: the rim's
// inner edge, the lid's edge, the spout's two ends and the handle's two ends (which pierce
// the body) are open.
// Throws std::invalid_argument for a bad level or a size that is not positive and finite.
Mesh tessellateTeapot(float size, int level);

}  // namespace shadecheck::scenes
