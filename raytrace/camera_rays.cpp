#include "raytrace/camera_rays.h"

#include <algorithm>

namespace shadecheck::raytrace {

CameraRays::CameraRays(const scenes::Camera& camera, int width, int height)
    : columns(width), zNear(camera.zNear), zFar(camera.zFar) {
    // In double: the inverse of a perspective matrix with a large far/near ratio loses
    // digits in float, and these directions are the reference.
    const glm::dmat4 inverse = glm::inverse(glm::dmat4(camera.projection));
    const glm::dvec3 c0(inverse[0]), c1(inverse[1]), c2(inverse[2]), c3(inverse[3]);
    for (int x = 0; x < (width + 3) / 4 * 4; ++x) {
        double ndcX = (std::min(x, width - 1) + 0.5) / width * 2.0 - 1.0;
        const glm::dvec3 term = ndcX * c0;
        columnX.push_back(term.x);
        columnY.push_back(term.y);
        columnZ.push_back(term.z);
    }
    rowTerm.resize(static_cast<std::size_t>(height));
    for (int y = 0; y < height; ++y) {
        double ndcY = 1.0 - (y + 0.5) / height * 2.0;
        rowTerm[static_cast<std::size_t>(y)] = ndcY * c1 + c3 - c2;
    }
}

// A row of the block at a time: its four columns are adjacent doubles, one vector.
SHADECHECK_LANE_CLONES
void CameraRays::block(int x0, int y0, PrimaryRays& rays) const {
    const int w = width(), h = height();
    const std::size_t x = static_cast<std::size_t>(x0);
    for (int r = 0; r < 4; ++r) {
        const int y = y0 + r;
        const glm::dvec3 row = rowTerm[static_cast<std::size_t>(std::min(y, h - 1))];
        for (int c = 0; c < 4; ++c) {
            const int i = 4 * r + c;
            rays.active.on[i] = (x0 + c < w) & (y < h);  // no && : a branch would keep the loop scalar
            rays.direction.set(i, through(columnX[x + c], columnY[x + c], columnZ[x + c], row));
        }
    }
}

}  // namespace shadecheck::raytrace
