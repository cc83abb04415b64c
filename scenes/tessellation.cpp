// Sphere and cube tessellation; tessellation.h gives the layouts and the counts.
#include "scenes/tessellation.h"

#include <cmath>
#include <cstdint>
#include <numbers>
#include <sstream>
#include <stdexcept>
#include <string>

namespace shadecheck::scenes {

void checkTessellationLevel(int level) {
    if (level >= 1 && level <= maxTessellationLevel) return;
    throw std::invalid_argument("tessellation level " + std::to_string(level) + " is outside [1, " +
                                std::to_string(maxTessellationLevel) + "]");
}

void checkShapeSize(float size, const char* what) {
    if (std::isfinite(size) && size > 0.0f) return;
    std::ostringstream message;
    message << what << " must be positive and finite, got " << size;
    throw std::invalid_argument(message.str());
}

std::size_t sphereTriangleCount(int level) {
    checkTessellationLevel(level);
    const auto n = static_cast<std::size_t>(level);
    return 8 * n * (2 * n - 1);
}

Mesh tessellateSphere(glm::vec3 center, float radius, int level) {
    checkTessellationLevel(level);
    checkShapeSize(radius, "sphere radius");
    if (!(std::isfinite(center.x) && std::isfinite(center.y) && std::isfinite(center.z)))
        throw std::invalid_argument("sphere center must be finite");

    const std::uint32_t n = static_cast<std::uint32_t>(level);
    const std::uint32_t slices = 4 * n;  // around z: four quarter turns of n segments
    const std::uint32_t stacks = 2 * n;  // pole to pole: two quarter turns
    const double step = std::numbers::pi / (2.0 * n);

    Mesh mesh;
    const std::size_t vertexCount = 2 + std::size_t{slices} * (stacks - 1);
    mesh.positions.reserve(vertexCount);
    mesh.normals.reserve(vertexCount);
    mesh.triangles.reserve(sphereTriangleCount(level));

    // The unit direction is computed in double and the position rounded once, so that
    // |p - c| = r to float precision; the normal is that direction, not p - c, which
    // would carry the position's rounding error.
    const glm::dvec3 origin(center);
    auto addVertex = [&](glm::dvec3 direction) {
        mesh.positions.emplace_back(origin + static_cast<double>(radius) * direction);
        mesh.normals.emplace_back(direction);
    };

    // Spherical coordinates: polar angle theta from +z, azimuth phi from +x towards +y,
    // d = (sin theta cos phi, sin theta sin phi, cos theta).
    addVertex({0.0, 0.0, 1.0});
    for (std::uint32_t k = 1; k < stacks; ++k) {
        const double theta = k * step;
        for (std::uint32_t j = 0; j < slices; ++j) {
            const double phi = j * step;
            addVertex({std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi), std::cos(theta)});
        }
    }
    addVertex({0.0, 0.0, -1.0});

    // Ring k (1 .. stacks-1), vertex j (taken modulo slices, so the seam is shared).
    auto ring = [&](std::uint32_t k, std::uint32_t j) { return 1 + (k - 1) * slices + j % slices; };
    const std::uint32_t north = 0;
    const std::uint32_t south = 1 + (stacks - 1) * slices;

    // Orientation: going south (theta up) then east (phi up) is counter-clockwise seen
    // from outside, since dP/dtheta x dP/dphi = sin(theta) d points outward.
    for (std::uint32_t j = 0; j < slices; ++j) mesh.triangles.emplace_back(north, ring(1, j), ring(1, j + 1));
    for (std::uint32_t k = 1; k + 1 < stacks; ++k) {
        for (std::uint32_t j = 0; j < slices; ++j) {
            const std::uint32_t a = ring(k, j), b = ring(k + 1, j), c = ring(k + 1, j + 1), d = ring(k, j + 1);
            mesh.triangles.emplace_back(a, b, c);
            mesh.triangles.emplace_back(a, c, d);
        }
    }
    for (std::uint32_t j = 0; j < slices; ++j)
        mesh.triangles.emplace_back(ring(stacks - 1, j), south, ring(stacks - 1, j + 1));
    return mesh;
}

Mesh tessellateCube(float size) {
    checkShapeSize(size, "cube size");
    const float h = 0.5f * size;
    Mesh mesh;
    for (int axis = 0; axis < 3; ++axis) {
        for (float sign : {1.0f, -1.0f}) {
            // Outward normal n and tangents with t1 x t2 = n (t2 = n x t1 for an
            // orthonormal triple), so the corners n - t1 - t2, n + t1 - t2, n + t1 + t2,
            // n - t1 + t2 (times h) run counter-clockwise seen from outside.
            glm::vec3 normal(0.0f);
            normal[axis] = sign;
            glm::vec3 t1(0.0f);
            t1[(axis + 1) % 3] = 1.0f;
            const glm::vec3 t2 = glm::cross(normal, t1);
            const auto base = static_cast<std::uint32_t>(mesh.positions.size());
            for (glm::vec2 s : {glm::vec2(-1, -1), glm::vec2(1, -1), glm::vec2(1, 1), glm::vec2(-1, 1)}) {
                mesh.positions.push_back(h * (normal + s.x * t1 + s.y * t2));
                mesh.normals.push_back(normal);
            }
            mesh.triangles.emplace_back(base, base + 1, base + 2);
            mesh.triangles.emplace_back(base, base + 2, base + 3);
        }
    }
    return mesh;
}

}  // namespace shadecheck::scenes
