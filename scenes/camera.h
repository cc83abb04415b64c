// The camera-side math both engines share: the depth range that sees every object, and
// the matrices that take an object to eye space.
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

// Object to eye: view * model, multiplied in double and rounded once. Both engines
// use it, so their eye-space geometry is the same floats.
glm::mat4 modelViewMatrix(const glm::mat4& view, const glm::mat4& model);

// Normals to eye space: the inverse transpose of modelView's upper 3x3 (normals stay
// perpendicular to surfaces under non-uniform scale), inverted in double and rounded
// once. Throws std::invalid_argument for a singular transform (a zero scale).
glm::mat3 normalMatrix(const glm::mat4& modelView);

}  // namespace shadecheck::scenes
