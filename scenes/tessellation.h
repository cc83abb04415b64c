// Triangle meshes for the scene language's analytic shapes: the sphere and the cube.
#pragma once

#include <cstddef>

#include <glm/glm.hpp>

#include "scenes/mesh.h"

namespace shadecheck::scenes {

// The tessellation level n is the number of segments per quarter turn, so that spheres
// and the teapot (whose body is four quarter-turn patches around its axis) get the same
// angular resolution: one edge spans pi/(2n) radians of a great circle or of the body.
inline constexpr int defaultTessellationLevel = 12;
inline constexpr int maxTessellationLevel = 512;

// Throw std::invalid_argument unless 1 <= level <= maxTessellationLevel, or unless a
// shape's size (radius, edge, teapot size; `what` names it) is positive and finite. The
// parser reports bad values with their location first; these are the second line of defence.
void checkTessellationLevel(int level);
void checkShapeSize(float size, const char* what);

// Triangles of tessellateSphere(..., n): 4n slices times 2n stacks, where the two polar
// stacks are fans of 4n triangles and the other 2n-2 stacks are 4n quads of two
// triangles each: 8n + 8n(2n-2) = 8n(2n-1); 2208 at the default level 12.
// Throws std::invalid_argument for a bad level.
std::size_t sphereTriangleCount(int level);

// A UV sphere with its poles on the z axis, as gluSphere: 4n slices around z and 2n
// stacks from the +z pole to the -z pole. Every position lies on the sphere (it is
// inscribed: the mesh is inside the true surface), every normal is the analytic unit
// direction from the center, and no triangle has zero area. Layout: vertex 0 is the +z
// pole, then 2n-1 rings of 4n vertices from north to south (ring k at polar angle
// k pi/(2n), vertex j at azimuth j pi/(2n)), then the -z pole; 2 + 4n(2n-1) vertices,
// shared between neighbouring triangles, so the mesh is closed.
// Throws std::invalid_argument for a bad level, radius (not positive and finite) or a
// non-finite center.
Mesh tessellateSphere(glm::vec3 center, float radius, int level);

// The hw2 `cube size`, as glutSolidCube(size): edge `size`, centered at the origin,
// 6 faces of 4 vertices (24) with the face's outward axis as normal, 12 triangles.
// Throws std::invalid_argument unless size is positive and finite.
Mesh tessellateCube(float size);

}  // namespace shadecheck::scenes
