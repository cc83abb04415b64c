// The depth range a camera needs to see every object of a scene.
#pragma once

#include <vector>

#include <glm/glm.hpp>

#include "scenes/scene.h"

namespace shadecheck::scenes {

struct DepthRange {
    float zNear;
    float zFar;
};

// Near and far planes that enclose all objects in front of the eye, with a margin;
// near is kept at least far / 10^4 so a 32-bit float depth buffer still resolves
// depth across the range. A scene with nothing in front of the eye gets [0.1, 100].
DepthRange chooseDepthRange(const glm::mat4& view, const std::vector<Object>& objects);

}  // namespace shadecheck::scenes
