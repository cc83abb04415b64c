// The teapot's true surface in eye space, for `exact`: a tessellated hit refined onto its patches.
#pragma once

#include <iosfwd>
#include <optional>

#include <glm/glm.hpp>

#include "scenes/teapot_patches.h"

namespace shadecheck::raytrace {

// The tessellation level Embree intersects in `exact` mode before each hit is refined.
// Level 32 (65536 triangles): its hits start Newton close enough that 97% of the
// lecture scene's converge in 2-3 steps, and the mesh lies within 1.2e-3 of the size of
// the surface, so inflating it by that stays a thin shell; a finer level would cost BVH
// build time for no accuracy (the root is the same). docs/PRECISION.md, "11. The true teapot".
inline constexpr int exactTeapotLevel = 32;

// A `teapot size` under its modelview, kept in double.
struct TeapotSurface {
    int level = exactTeapotLevel;   // of the mesh whose hits are refined
    glm::dmat4 newellToEye{1.0};    // modelView * newellToTeapot(size)
    glm::dmat4 eyeToNewell{1.0};    // its inverse: rays are solved in Newell's frame
    glm::dmat3 normalToEye{1.0};    // inverse transpose of newellToEye's 3x3 part
    // Newton's |F| goal in Newell's units (the teapot is 6.5 of them long): 1e-12 of them.
    double tolerance = 1e-12;
    // A bound on how far the level's mesh lies from the surface, in eye space: the mesh
    // inflated by it encloses the surface (eye_scene.cpp).
    double meshGap = 0.0;
};

TeapotSurface makeTeapotSurface(const glm::dmat4& modelView, float size, int level = exactTeapotLevel);

// A bound on the distance between tessellateTeapot(size 2, level)'s triangles and the
// surface, in Newell's units (size 2 is his own scale): the sag along the surface normal
// at each triangle's edge midpoints and centroid, times 4/3 + 1/6 for what lies between
// (docs/PRECISION.md, "The true teapot"). Level 32: 2.4e-3 (the spout's base).
// sampleNewellMeshGap computes it (458,752 patch evaluations at level 32, ~30 ms);
// newellMeshGap gives the same bits, exactTeapotLevel's from a constant.
double sampleNewellMeshGap(int level);
double newellMeshGap(int level);

// A ray's hit on the surface.
struct RefinedHit {
    double t = 0.0;                  // origin + t * direction = position
    glm::dvec3 position{0.0};        // eye space
    glm::dvec3 normal{0.0};          // eye space, unit, outward: dS/du x dS/dv, or its limit
    scenes::PatchCoordinates where;  // the patch and (u, v) in [0, 1]^2
    int iterations = 0;              // Newton steps, over all patches tried
};

// Refines the hit of mesh triangle primID at Embree's barycentrics (b1, b2): Newton from
// that point's (u, v). A root outside its patch continues from the edge it crossed into
// the neighbouring patch (teapotNeighbour), up to three patches. nullopt (the caller
// keeps the tessellated hit) when Newton does not converge, or the root lies beyond an
// open edge (the ray passes the rim or the spout's mouth: the mesh was hit, the surface not).
std::optional<RefinedHit> refineTeapotHit(const TeapotSurface& surface, glm::dvec3 origin, glm::dvec3 direction,
                                          unsigned primID, double b1, double b2);

std::ostream& operator<<(std::ostream& out, const RefinedHit& hit);

}  // namespace shadecheck::raytrace
