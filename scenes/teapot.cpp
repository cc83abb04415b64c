// Utah teapot tessellation from Newell's Bezier patches; teapot.h gives layout and counts.
#include "scenes/teapot.h"

#include <cstdint>

#include "scenes/bezier_patch.h"
#include "scenes/teapot_patches.h"
#include "scenes/tessellation.h"

namespace shadecheck::scenes {

std::size_t teapotTriangleCount(int level) {
    checkTessellationLevel(level);
    const auto n = static_cast<std::size_t>(level);
    return 64 * n * n;
}

Mesh tessellateTeapot(float size, int level) {
    checkTessellationLevel(level);
    checkShapeSize(size, "teapot size");

    const auto n = static_cast<std::uint32_t>(level);
    const std::uint32_t side = n + 1;
    Mesh mesh;
    mesh.positions.reserve(teapotPatchCount * side * side);
    mesh.normals.reserve(teapotPatchCount * side * side);
    mesh.triangles.reserve(teapotTriangleCount(level));

    for (int patch = 0; patch < teapotPatchCount; ++patch) {
        const ControlNet& net = teapotControlNet(patch);
        const auto base = static_cast<std::uint32_t>(mesh.positions.size());
        for (std::uint32_t i = 0; i <= n; ++i) {
            for (std::uint32_t j = 0; j <= n; ++j) {
                const double u = double(j) / n, v = double(i) / n;
                const PatchSample point = evaluatePatch(net, u, v);
                mesh.positions.emplace_back(newellToTeapotPoint(point.position, size));
                mesh.normals.emplace_back(glm::normalize(newellToTeapotNormal(outwardNormal(point, u, v))));
            }
        }
        // Quad (i, j): a = (i, j), b = (i, j+1) one step in u, c = (i+1, j+1),
        // d = (i+1, j) one step in v. (b - a) x (c - a) ~ dP/du x dP/dv points outward,
        // so a b c and a c d are counter-clockwise seen from outside.
        for (std::uint32_t i = 0; i < n; ++i) {
            for (std::uint32_t j = 0; j < n; ++j) {
                const std::uint32_t a = base + i * side + j, b = a + 1, c = a + side + 1, d = a + side;
                mesh.triangles.emplace_back(a, b, c);
                mesh.triangles.emplace_back(a, c, d);
            }
        }
    }
    return mesh;
}

}  // namespace shadecheck::scenes
