// The implementation-error budget: how far apart the rasterizer and the tracer may be in
// the same shading mode, on interior pixels, before it is a bug (docs/PRECISION.md,
// section 6).
#pragma once

#include <algorithm>

namespace shadecheck::shading {

// Per pixel, in linear radiance, max over R, G, B, beyond the picture's local slope:
//     1e-5 max(A, 1) + 5e-7 s S
//   A: the radiance the lit terms can reach in one channel (scenes::Scene::lightingScale):
//      the float rounding of every term is relative to it. Scenes dimmer than 1 keep 1.
//   s: the largest shininess in the scene; S: the pixel's own specular term (the
//      reference's layer specular.*). Float pow(N.H, s) turns an ulp of N.H near 1 into
//      s ulp of the lobe, and llvmpipe's pow adds about 1.1e-7 s relative (PLATFORM_FACTS
//      "Agreement": 3e-6, 2.8e-5, 2.1e-4 at s = 10, 100, 1000 on lobes of 1, inside this
//      with a 2x margin); an error relative to the lobe is zero where the lobe is.
inline constexpr double budgetFloor = 1e-5;         // linear radiance, per unit of max(A, 1)
inline constexpr double budgetPerShininess = 5e-7;  // relative to S, per unit of s

// The part every pixel gets: the gate's bound on interior.excess.
inline double implementationBudgetFloor(double lightingScale) { return budgetFloor * std::max(lightingScale, 1.0); }
// The relative error the specular term may carry: compare::CompareOptions::specularRelativeError.
inline double specularRelativeBudget(double maxShininess) { return budgetPerShininess * maxShininess; }
// The largest budget any pixel can get (S <= A): a scalar bound for checks that do not
// look at the specular layer.
inline double implementationErrorBudget(double maxShininess, double lightingScale) {
    return implementationBudgetFloor(lightingScale) + specularRelativeBudget(maxShininess) * lightingScale;
}
// The formula as reports quote it (the constants above; a test holds them together).
inline constexpr const char* implementationErrorBudgetFormula = "budget 1e-5 max(A, 1) + 5e-7 s S";

}  // namespace shadecheck::shading
