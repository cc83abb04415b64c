// The shading formulas of shading/blinn_phong.glsl, compiled as C++ float code.
#pragma once

#include <glm/glm.hpp>

#include <type_traits>

#include "shading/float_pow.h"

// Included inside the namespace, after `using namespace glm;`, so that the GLSL names
// (vec3, dot, normalize, ...) resolve to GLM's without leaking anywhere else, and pow
// to shading::pow (shading/float_pow.h: found before GLM's, which the using-directive
// only makes visible from the global namespace).
// Float-only, as on the GPU: promotion to double and narrowing are errors inside it.
namespace shadecheck::shading {
using namespace glm;
#pragma GCC diagnostic push
#pragma GCC diagnostic error "-Wdouble-promotion"
#pragma GCC diagnostic error "-Wfloat-conversion"
#include "shading/blinn_phong.glsl"
#pragma GCC diagnostic pop

// The calls the .glsl makes on scalars resolve to float overloads (GLM's max
// template) and pow to shading/float_pow.h's.
static_assert(std::is_same_v<decltype(pow(1.0f, 1.0f)), float>);
static_assert(std::is_same_v<decltype(max(1.0f, 0.0f)), float>);
static_assert(std::is_same_v<decltype(dot(vec3(1.0f), vec3(1.0f))), float>);
static_assert(std::is_same_v<decltype(length(vec3(1.0f))), float>);
}  // namespace shadecheck::shading
