// The implementation-error budget: how far apart the rasterizer and the tracer may be in
// the same shading mode, on interior pixels, before it is a bug (docs/PRECISION.md).
#pragma once

#include <algorithm>

namespace shadecheck::shading {

// (1e-5 + 5e-7 s) max(A, 1), in linear radiance, max over R, G, B.
//   s: the largest shininess in the scene. Nearly all of the difference is float
//      pow(N.H, s): a 1-ulp change of N.H near 1 moves the lobe by about s ulp, and
//      llvmpipe's pow adds about 1.1e-7 s relative (PLATFORM_FACTS "Agreement": 3e-6,
//      2.8e-5, 2.1e-4 measured at s = 10, 100, 1000, inside this with a 2x margin).
//   A: the radiance the lit terms can reach (scenes::Scene::lightingScale): every
//      error above is relative to it. Scenes dimmer than 1 keep the budget of 1.
inline constexpr double budgetFloor = 1e-5;         // linear radiance
inline constexpr double budgetPerShininess = 5e-7;  // per unit of s
inline double implementationErrorBudget(double maxShininess, double lightingScale) {
    return (budgetFloor + budgetPerShininess * maxShininess) * std::max(lightingScale, 1.0);
}
// The formula as reports quote it (the constants above; a test holds them together).
inline constexpr const char* implementationErrorBudgetFormula = "budget (1e-5 + 5e-7 s) max(A, 1)";

}  // namespace shadecheck::shading
