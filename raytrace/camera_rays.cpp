#include "raytrace/camera_rays.h"

namespace shadecheck::raytrace {

CameraRays::CameraRays(const scenes::Camera& camera, int width, int height)
    : zNear(camera.zNear), zFar(camera.zFar) {
    // In double: the inverse of a perspective matrix with a large far/near ratio loses
    // digits in float, and these directions are the reference.
    const glm::dmat4 inverse = glm::inverse(glm::dmat4(camera.projection));
    const glm::dvec3 c0(inverse[0]), c1(inverse[1]), c2(inverse[2]), c3(inverse[3]);
    columnTerm.resize(static_cast<std::size_t>(width));
    for (int x = 0; x < width; ++x) {
        double ndcX = (x + 0.5) / width * 2.0 - 1.0;
        columnTerm[static_cast<std::size_t>(x)] = ndcX * c0;
    }
    rowTerm.resize(static_cast<std::size_t>(height));
    for (int y = 0; y < height; ++y) {
        double ndcY = 1.0 - (y + 0.5) / height * 2.0;
        rowTerm[static_cast<std::size_t>(y)] = ndcY * c1 + c3 - c2;
    }
}

// One loop over the lanes, vectorized in the AVX-512 and AVX2 builds (gathers of the
// column and row terms, then the same double operations lane by lane).
[[gnu::target_clones("avx512f", "avx2", "default")]]
void CameraRays::block(int x0, int y0, PrimaryRays& rays) const {
    const int w = width(), h = height();
    for (int i = 0; i < packetLanes; ++i) {
        const int x = x0 + i % 4, y = y0 + i / 4;
        const int inside = (x < w) & (y < h);  // no && : a branch would keep the loop scalar
        rays.active.on[i] = inside;
        rays.direction.set(i, direction(inside ? x : x0, inside ? y : y0));
    }
}

}  // namespace shadecheck::raytrace
