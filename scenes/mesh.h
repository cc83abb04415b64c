// A triangle mesh with one normal per vertex, in the coordinates of its object.
#pragma once

#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

namespace shadecheck::scenes {

struct Mesh {
    std::vector<glm::vec3> positions;
    std::vector<glm::vec3> normals;      // one per position, unit length
    std::vector<glm::uvec3> triangles;   // counter-clockwise seen from outside (GL front face)

    std::size_t triangleCount() const { return triangles.size(); }
};

}  // namespace shadecheck::scenes
