#include "scenes/camera.h"

#include <algorithm>
#include <limits>
#include <stdexcept>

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

glm::mat4 modelViewMatrix(const glm::mat4& view, const glm::mat4& model) {
    return glm::mat4(glm::dmat4(view) * glm::dmat4(model));
}

glm::mat3 normalMatrix(const glm::mat4& modelView) {
    const glm::dmat3 linear{glm::dmat4(modelView)};
    if (glm::determinant(linear) == 0.0) {
        throw std::invalid_argument("the object's transform is singular (a zero scale): it has no normal matrix");
    }
    return glm::mat3(glm::transpose(glm::inverse(linear)));
}

}  // namespace shadecheck::scenes
