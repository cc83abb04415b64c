// Wavefront OBJ files read into a Mesh: positions, per-corner normals, triangulated faces.
#pragma once

#include <filesystem>
#include <stdexcept>
#include <string>

#include "scenes/mesh.h"

namespace shadecheck::scenes {

// An OBJ file that cannot be used. what() is one line, path first, e.g.
// "models/bunny.obj: face 12 has vertex index 40, but the file defines 38 vertices";
// the scene parser puts the scene's file:line:col in front of it.
class ObjError : public std::runtime_error {
public:
    ObjError(std::filesystem::path path, const std::string& problem);

    const std::filesystem::path& path() const { return filePath; }

private:
    std::filesystem::path filePath;
};

// Reads the faces of an OBJ file (through tinyobjloader) as one Mesh:
// - `v` and `vn` are used; texture coordinates, materials (the scene gives those),
//   groups, lines and points are ignored. Indices may be 1-based or negative (relative
//   to the last vertex or normal defined before the face).
// - Each distinct (position, normal) pair of the faces' corners becomes one vertex, so a
//   position with several normals is split; unused positions are left out.
// - Polygons are triangulated by ear clipping in their plane, keeping their winding
//   (OBJ faces are counter-clockwise seen from outside), so concave polygons work.
// - Normals from the file are normalized. A corner without one, or whose normal has zero
//   length or is not finite, gets the face normal (flat shading): the polygon's normal
//   by Newell's method, or the triangle's own where the polygon's is zero. A triangle
//   that needs a face normal but has zero area (it covers no pixel) is left out.
// Throws ObjError when the file is missing or unreadable, when tinyobjloader rejects it,
// for a vertex or normal index outside the defined ones, a non-finite position, a face
// with fewer than 3 or more than 255 corners (tinyobjloader's limit), or no triangles.
Mesh loadObj(const std::filesystem::path& path);

}  // namespace shadecheck::scenes
