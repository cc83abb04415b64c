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

}  // namespace shadecheck::raytrace
