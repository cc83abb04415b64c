#include "scenes/camera.h"

#include <algorithm>
#include <limits>

namespace shadecheck::scenes {

namespace {

// Eye-space depth (distance along the view axis; the eye looks down -z).
float depthOf(const glm::mat4& modelView, glm::vec3 point) {
    return -(modelView * glm::vec4(point, 1.0f)).z;
}

}  // namespace

DepthRange chooseDepthRange(const glm::mat4& view, const std::vector<Object>& objects) {
    float nearest = std::numeric_limits<float>::max();
    float farthest = -std::numeric_limits<float>::max();
    auto include = [&](float depth) {
        nearest = std::min(nearest, depth);
        farthest = std::max(farthest, depth);
    };
    for (const Object& object : objects) {
        glm::mat4 modelView = view * object.model;
        for (glm::vec3 p : object.mesh.positions) include(depthOf(modelView, p));
        if (object.sphere) {
            // The true surface bulges past its tessellation: take its bounding box.
            glm::vec3 c = object.sphere->center;
            float r = object.sphere->radius;
            for (int corner = 0; corner < 8; ++corner) {
                glm::vec3 offset((corner & 1) ? r : -r, (corner & 2) ? r : -r, (corner & 4) ? r : -r);
                include(depthOf(modelView, c + offset));
            }
        }
    }
    if (!(farthest > 0.0f)) return {0.1f, 100.0f};
    // 1% margins keep surfaces that touch the bounds off the clipping planes.
    float zFar = farthest * 1.01f;
    float zNear = std::max(nearest * 0.99f, zFar * 1e-4f);
    return {zNear, zFar};
}

}  // namespace shadecheck::scenes
