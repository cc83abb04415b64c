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
float cosinePower(float cosine, float exponent) {
    if (exponent == 0.0f) {
        return 1.0f;
    }
    if (cosine <= 0.0f) {
        return 0.0f;
    }
    return pow(cosine, exponent);
}

// The Blinn-Phong lobe max(N.H, 0)^shininess (0^0 = 1, see cosinePower).
float specularLobe(float nDotH, float shininess) {
    return cosinePower(nDotH, shininess);
}

// 1 / (c0 + c1 d + c2 d^2), d = distance from the surface point to the light.
float quadraticAttenuation(vec3 coefficients, float lightDistance) {
    return 1.0f / (coefficients.x + coefficients.y * lightDistance
                   + coefficients.z * lightDistance * lightDistance);
}

// The lecture's (and fixed-function OpenGL's) spot: with c = -L.D, D the unit direction
// the spot points in, 0 outside the cone (c < cosCutoff), else max(c, 0)^exponent, so
// exponent 0 gives 1 everywhere inside. A point exactly on the cutoff is inside.
// cosCutoff = cos(cutoff): compute it once on the CPU, so both engines test against
// the same float.
float spotFalloff(vec3 spotDirection, vec3 toLight, float cosCutoff, float exponent) {
    float c = dot(-toLight, spotDirection);
    if (c < cosCutoff) {
        return 0.0f;
    }
    return cosinePower(c, exponent);
}

// A directional light: towardsLight is the unit direction towards the light, eye space.
LightSample directionalLight(vec3 towardsLight, vec3 color) {
    LightSample light;
    light.toLight = towardsLight;
    light.intensity = color;
    return light;
}

// A point light without attenuation (the scene did not ask for it, so no term is
// computed). A light exactly at the surface point has no direction (L is NaN).
LightSample pointLight(vec3 lightPosition, vec3 color, vec3 surfacePosition) {
    LightSample light;
    light.toLight = normalize(lightPosition - surfacePosition);
    light.intensity = color;
    return light;
}

// A point light attenuated by 1 / (c0 + c1 d + c2 d^2); attenuation = (c0, c1, c2).
LightSample attenuatedPointLight(vec3 lightPosition, vec3 color, vec3 attenuation,
                                 vec3 surfacePosition) {
    LightSample light = pointLight(lightPosition, color, surfacePosition);
    float d = length(lightPosition - surfacePosition);
    light.intensity = light.intensity * quadraticAttenuation(attenuation, d);
    return light;
}

// A spot light, attenuated like a point light: color * atten * spotFalloff.
// spotDirection is unit length; pass attenuation (1, 0, 0) for none (atten is then
// exactly 1).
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
LightTerms blinnPhong(LightSample light, vec3 normal, vec3 toEye, vec3 diffuse,
                      vec3 specular, float shininess) {
    LightTerms terms;
    terms.diffuse = light.intensity * diffuse * max(dot(normal, light.toLight), 0.0f);

    // When L = -E, L + E is zero and normalize(0) is NaN: there is no half vector.
    // The light is then exactly behind the surface as seen from the eye (N.L and N.E
    // cannot both be positive), so the specular term is defined as 0. The test is
    // |L + E|^2 < 1e-12 rather than == 0: below that, L and E (each rounded to about
    // 6e-8 upstream) fix the direction of L + E only to within about 10%, and a
    // squared length under 1.2e-38 would be a denormal, which llvmpipe flushes to 0
    // (so normalize gives inf and NaN) while C++ keeps it.
    vec3 halfSum = light.toLight + toEye;
    if (dot(halfSum, halfSum) < 1.0e-12f) {
        terms.specular = vec3(0.0f);
        return terms;
    }
    vec3 halfVector = normalize(halfSum);
    terms.specular = light.intensity * specular
                     * specularLobe(dot(normal, halfVector), shininess);
    return terms;
}

// No light at all: both terms zero.
LightTerms noLight() {
    LightTerms terms;
    terms.diffuse = vec3(0.0f);
    terms.specular = vec3(0.0f);
    return terms;
}

// The sum of two lights' terms, part by part.
LightTerms addTerms(LightTerms a, LightTerms b) {
    LightTerms terms;
    terms.diffuse = a.diffuse + b.diffuse;
    terms.specular = a.specular + b.specular;
    return terms;
}

// The pixel's color: emission + ambient + all lights' diffuse + all lights' specular.
// Ambient and emission are added as-is; they do not multiply any light.
vec3 shadedColor(vec3 ambient, vec3 emission, LightTerms total) {
    return emission + ambient + total.diffuse + total.specular;
}
