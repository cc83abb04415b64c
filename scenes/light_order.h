// The one order in which both engines sum a scene's lights.
#pragma once

#include <cstddef>
#include <vector>

#include "scenes/scene.h"

namespace shadecheck::scenes {

// The kinds in the order they are summed: directional, point, spot. The rasterizer's
// shader has one loop per kind, each with a compile-time count (raster/shaders/
// lighting.glsl), so it can sum only kind after kind; the tracer follows it. Float
// addition is not associative: in scene order instead, a point, point, directional
// scene's sum has other bits at 11% of random points (tests/test_light_order.cpp).
// Keep in sync: lighting.glsl's loops.
inline constexpr LightType lightSumKinds[] = {LightType::directional, LightType::point, LightType::spot};

// The summation order of `lights` as indices into it: every directional light, then
// every point light, then every spot light, each kind in scene order.
std::vector<std::size_t> lightSumOrder(const std::vector<Light>& lights);

}  // namespace shadecheck::scenes
