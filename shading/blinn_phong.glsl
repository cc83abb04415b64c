// blinn_phong.glsl: shadecheck's shading formulas (Blinn-Phong, attenuation, spot
// falloff), written once and compiled twice: as GLSL 3.30 by the rasterizer (CMake
// embeds this text after its `#version 330 core` line) and as C++ by shading/shading.h
// (included inside namespace shadecheck::shading after `using namespace glm;`).
//
// Rules for editing: every line must be legal GLSL 3.30 AND legal C++20 with GLM 0.9.9.
// - Value parameters only: no in/out/inout, no references, no `auto`, no `::`.
// - Float literals carry `f` (`1.0f`): C++ would compute an unsuffixed `1.0` in double.
// - Structs are declared plainly and filled field by field: no constructors, no braces.
// - GLSL function names only (dot, max, pow, normalize, length); no swizzles (GLM has
//   them off), no preprocessor lines (no #version, #define or include guards).
// - Straight-line code: no if, else or loops; a case the formula treats apart is a
//   selection (c ? a : b) between values both computed. The C++ compile is then one
//   branch-free body that a compiler vectorizes when the tracer shades 16 rays at a
//   time (raytrace/shade.cpp); llvmpipe evaluates both sides of a branch
//   anyway. The side not selected may be NaN or infinite, never trapping: it is
//   discarded, not used in arithmetic. In C++, pow is shading/float_pow.h's.
// - Check both compilers after an edit: build and run tests/test_shading.cpp (the C++
//   compile against an independent double reference, plus a check of these rules),
//   and run glslangValidator on `#version 330 core`, this file and
//   shading/glsl_check_main.frag, a main() that calls every function (the command is
//   in that file).
// Keep in sync: the formula in shared/SCENE_LANGUAGE.md ("The shading model"), the
// double reference in tests/test_shading.cpp, the error bounds in docs/PRECISION.md.
//
// The formula (eye space, unit vectors, eye at the origin), for each light:
//     diffuse  = color * atten * spot * kd * max(N.L, 0)
//     specular = color * atten * spot * ks * max(N.H, 0)^shininess,  H = normalize(L + E)
//     atten    = 1 / (c0 + c1 d + c2 d^2),  spot = max(-L.D, 0)^exponent inside the cone
// and I = emission + ambient + sum of diffuse + sum of specular. The specular term is
// not gated on N.L > 0: the lecture's shader does not gate it, so neither do we.
// Where the formula has no value or float has no room, it takes a stated convention,
// the same in both compilers (docs/PRECISION.md, sections 2 and 7): pow(0, 0) = 1,
// no specular term at L = -E, a light at the surface point adds nothing, a cosine
// above 1 counts as 1, and radiance is limited to largestRadiance.

// Radiance is limited to largestRadiance (1e30), so that no sum or product of the
// formulas overflows to infinity. Colors, intensities and material factors may be any
// float up to 3.4e38 (the scene language allows it), so color * kd, color * atten and
// emission + ambient can overflow, and an infinite factor times a zero one (a light
// outside its spot cone, N.L = 0, a black material) is NaN. 1e30 is far above any
// image value anyone displays, and far enough below float's 3.4e38 that what the
// engines do with a result afterwards cannot overflow either: GL interpolates Gouraud
// values (perspective division included) and the tracer sums weighted vertex values
// and mirror terms (docs/PRECISION.md, section 7). Values below it keep their bits:
// min(x, 1e30) = x.
const float largestRadiance = 1.0e30f;

// radiance with each component limited to largestRadiance; radiance must be >= 0 and
// not NaN (min of NaN differs between GLSL implementations).
vec3 limitRadiance(vec3 radiance) {
    return min(radiance, vec3(largestRadiance));
}

// One light as seen from one surface point.
struct LightSample {
    vec3 toLight;   // L: unit vector from the surface point towards the light
    vec3 intensity; // the light's color times its attenuation and spot factor
};

// One light's contribution, kept in two parts: the engines write them to separate
// image layers (the specular layer shows where Gouraud misses highlights).
struct LightTerms {
    vec3 diffuse;
    vec3 specular;
};

// max(c, 0)^exponent for a cosine c and an exponent >= 0, defined everywhere.
// GLSL leaves pow(x, y) undefined for x < 0, and for x = 0 with y <= 0. llvmpipe
// computes pow as exp2(log2(x) * y): log2(0) * 0 is NaN, and a probe (Mesa 22.3.6)
// got pow(0, 0) = 0 and pow(-0.5, 0) = pow(-0.5, 2) = NaN, where C++ gives 1, 1 and
// 0.25. So the cases are spelled out, the same way in both compilers: exponent 0
// gives 1 (the limit of x^0), and c <= 0 gives 0 for any positive exponent.
// A cosine above 1 is taken as 1. The cosines come from dot products of vectors whose
// lengths are 1 only to a few ulp, so N.H rounds to 1 + 1.2e-7 at a highlight's peak;
// raised to a huge exponent that is no longer a cosine power but an overflow:
// (1 + 1.2e-7)^s is 1.13 at s = 1e6 and infinite from s = 7.4e8 (shininess may be
// any float), and the next product with a zero gives NaN. pow(1, s) = 1 exactly in
// both compilers (llvmpipe: exp2(log2(1) * s) = exp2(0)), so the lobe stays in
// [0, 1]; cosines up to 1 keep their bits.
float cosinePower(float cosine, float exponent) {
    float power = pow(min(cosine, 1.0f), exponent);
    return exponent == 0.0f ? 1.0f : (cosine <= 0.0f ? 0.0f : power);
}

// The Blinn-Phong lobe max(N.H, 0)^shininess (0^0 = 1, see cosinePower).
float specularLobe(float nDotH, float shininess) {
    return cosinePower(nDotH, shininess);
}

// 1 / (c0 + c1 d + c2 d^2), d = distance from the surface point to the light,
// limited to largestRadiance. The scene language allows c0 = 0 (inverse-linear and
// inverse-square falloff), and then the denominator reaches 0 at d = 0, or underflows
// to 0 for small d (c2 d^2 < 1e-38 is flushed to 0 by llvmpipe, and 1 / 0 is
// undefined in GLSL): a denominator below 1 / largestRadiance gives largestRadiance
// instead of dividing, in both compilers.
float quadraticAttenuation(vec3 coefficients, float lightDistance) {
    float denominator = coefficients.x + coefficients.y * lightDistance
                        + coefficients.z * lightDistance * lightDistance;
    return denominator < 1.0e-30f ? largestRadiance : 1.0f / denominator;
}

// The lecture's (and fixed-function OpenGL's) spot: with c = -L.D, D the unit direction
// the spot points in, 0 outside the cone (c < cosCutoff), else max(c, 0)^exponent, so
// exponent 0 gives 1 everywhere inside. A point exactly on the cutoff is inside.
// cosCutoff = cos(cutoff): compute it once on the CPU, so both engines test against
// the same float.
float spotFalloff(vec3 spotDirection, vec3 toLight, float cosCutoff, float exponent) {
    float c = dot(-toLight, spotDirection);
    return c < cosCutoff ? 0.0f : cosinePower(c, exponent);
}

// A directional light: towardsLight is the unit direction towards the light, eye space.
LightSample directionalLight(vec3 towardsLight, vec3 color) {
    LightSample light;
    light.toLight = towardsLight;
    light.intensity = color;
    return light;
}

// A point light without attenuation (the scene did not ask for it, so no term is
// computed).
// A light at the surface point (closer than 1e-18) lights it with nothing: L = 0 and
// intensity 0, so both of its terms are exactly 0. There L = normalize(0) has no
// direction (NaN in both compilers), and with c0 = 0 the attenuation is 1/0. Why 0
// rather than some direction: a light on a surface lies in the surface's tangent plane,
// so the points around it see it at grazing incidence (N.L -> 0 as they approach, and
// N.L = 0 exactly on a plane); no other choice is the limit from every side. 1e-18:
// below it the squared distance (< 1e-36) nears float's smallest normal number
// (1.2e-38), under which llvmpipe flushes it to 0 (normalize then gives inf and NaN)
// and C++ keeps a denormal; the parser uses the same length limit for directions.
// A light farther than 1e18 (legal: lights need only be finite) has a squared distance
// beyond 1e36 that overflows float from 1.8e19 on, and normalize would give 0 there:
// the offset is scaled by 1e-20 first, which changes its direction by rounding only.
LightSample pointLight(vec3 lightPosition, vec3 color, vec3 surfacePosition) {
    vec3 offset = lightPosition - surfacePosition;
    float squaredDistance = dot(offset, offset);
    vec3 direction = normalize(squaredDistance > 1.0e36f ? offset * 1.0e-20f : offset);
    bool atSurface = squaredDistance < 1.0e-36f;
    LightSample light;
    light.toLight = atSurface ? vec3(0.0f) : direction;
    light.intensity = atSurface ? vec3(0.0f) : color;
    return light;
}

// |lightPosition - surfacePosition|, finite for any two finite points: beyond 1e18 it is
// measured on the offset scaled by 1e-20 (its square would overflow, and 0 * inf in
// c1 d is NaN), and limited to 1e38 (the offset of two points near float's maximum
// can be longer than any float). Nearer, the plain length, bit for bit.
float lightDistance(vec3 lightPosition, vec3 surfacePosition) {
    vec3 offset = lightPosition - surfacePosition;
    float farDistance = min(length(offset * 1.0e-20f) * 1.0e20f, 1.0e38f);
    return dot(offset, offset) > 1.0e36f ? farDistance : length(offset);
}

// A point light attenuated by 1 / (c0 + c1 d + c2 d^2); attenuation = (c0, c1, c2).
// color * atten is limited to largestRadiance: a color near float's maximum times an
// attenuation above 1 (c0 < 1, or c0 = 0 near the light) overflows. At the surface
// point the intensity stays 0 (0 times the limited attenuation).
LightSample attenuatedPointLight(vec3 lightPosition, vec3 color, vec3 attenuation,
                                 vec3 surfacePosition) {
    LightSample light = pointLight(lightPosition, color, surfacePosition);
    float d = lightDistance(lightPosition, surfacePosition);
    light.intensity = limitRadiance(light.intensity * quadraticAttenuation(attenuation, d));
    return light;
}

// A spot light without attenuation (the scene did not ask for it): the point light's
// sample times the spot falloff. spotLight() with attenuation (1, 0, 0) is the same
// while the color is below largestRadiance, but limits a brighter one to it first.
LightSample unattenuatedSpotLight(vec3 lightPosition, vec3 spotDirection, float cosCutoff,
                                  float exponent, vec3 color, vec3 surfacePosition) {
    LightSample light = pointLight(lightPosition, color, surfacePosition);
    light.intensity = light.intensity
                      * spotFalloff(spotDirection, light.toLight, cosCutoff, exponent);
    return light;
}

// A spot light, attenuated like a point light: color * atten * spotFalloff.
// spotDirection is unit length; attenuation (1, 0, 0) gives atten exactly 1 (a scene
// without attenuation takes unattenuatedSpotLight instead, as the shader does).
LightSample spotLight(vec3 lightPosition, vec3 spotDirection, float cosCutoff,
                      float exponent, vec3 color, vec3 attenuation,
                      vec3 surfacePosition) {
    LightSample light = attenuatedPointLight(lightPosition, color, attenuation,
                                             surfacePosition);
    light.intensity = light.intensity
                      * spotFalloff(spotDirection, light.toLight, cosCutoff, exponent);
    return light;
}

// One light's Blinn-Phong terms at a surface point: N the unit normal, E (toEye) the
// unit vector towards the eye, kd/ks (diffuse/specular) the material colors.
//     diffuse  = intensity * kd * max(N.L, 0)
//     specular = intensity * ks * max(N.H, 0)^shininess,  H = normalize(L + E)
// The products intensity * kd and intensity * ks are limited to largestRadiance before
// the cosine factors (<= 1) multiply them: an infinite product times N.L = 0 would be
// NaN.
LightTerms blinnPhong(LightSample light, vec3 normal, vec3 toEye, vec3 diffuse,
                      vec3 specular, float shininess) {
    LightTerms terms;
    terms.diffuse = limitRadiance(light.intensity * diffuse)
                    * max(dot(normal, light.toLight), 0.0f);

    // When L = -E, L + E is zero and normalize(0) is NaN: there is no half vector.
    // The light is then exactly behind the surface as seen from the eye (N.L and N.E
    // cannot both be positive), so the specular term is defined as 0. The test is
    // |L + E|^2 < 1e-12 rather than == 0: below that, L and E (each rounded to about
    // 6e-8 upstream) fix the direction of L + E only to within about 10%, and a
    // squared length under 1.2e-38 would be a denormal, which llvmpipe flushes to 0
    // (so normalize gives inf and NaN) while C++ keeps it.
    vec3 halfSum = light.toLight + toEye;
    vec3 halfVector = normalize(halfSum);
    vec3 lobe = limitRadiance(light.intensity * specular)
                * specularLobe(dot(normal, halfVector), shininess);
    terms.specular = dot(halfSum, halfSum) < 1.0e-12f ? vec3(0.0f) : lobe;
    return terms;
}

// No light at all: both terms zero.
LightTerms noLight() {
    LightTerms terms;
    terms.diffuse = vec3(0.0f);
    terms.specular = vec3(0.0f);
    return terms;
}

// The sum of two lights' terms, part by part, limited to largestRadiance (two terms
// of up to 1e30 each must not add up past it, light after light).
LightTerms addTerms(LightTerms a, LightTerms b) {
    LightTerms terms;
    terms.diffuse = limitRadiance(a.diffuse + b.diffuse);
    terms.specular = limitRadiance(a.specular + b.specular);
    return terms;
}

// One step of the sum over the lights: the running sum plus this light's terms at the
// point. Both engines' loops take it, over the lights in scenes/light_order.h's order
// (directional, point, spot, each kind in scene order): float addition is not
// associative, so the order is part of the result. The loops themselves are written
// per engine (this file has none; GLSL loops over each kind with a compile-time count,
// C++ over a vector): raster/shaders/lighting.glsl, raytrace/shade.cpp.
LightTerms addLight(LightTerms total, LightSample light, vec3 normal, vec3 toEye,
                    vec3 diffuse, vec3 specular, float shininess) {
    return addTerms(total, blinnPhong(light, normal, toEye, diffuse, specular, shininess));
}

// The pixel's color: emission + ambient + all lights' diffuse + all lights' specular.
// Ambient and emission are added as-is; they do not multiply any light. Added in that
// order, each partial sum limited to largestRadiance (emission and ambient are
// material colors, up to 3.4e38 each).
vec3 shadedColor(vec3 ambient, vec3 emission, LightTerms total) {
    vec3 constant = limitRadiance(emission + ambient);
    return limitRadiance(limitRadiance(constant + total.diffuse) + total.specular);
}
