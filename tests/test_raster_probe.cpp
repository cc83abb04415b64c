// The formula probe: the GLSL compile of shading/blinn_phong.glsl, run by llvmpipe on
// arrays of inputs (raster/formula_probe.h), against the C++ compile (shading/shading.h)
// and a double-precision reference written here from the formula. The measured errors
// and the reasons for these bounds are in docs/PRECISION.md, section "GLSL on llvmpipe
// against C++ and double" (random inputs) and section 7.5 (the adversarial grids); the
// `[ measured ]` lines printed here are their numbers.
#include "raster/formula_probe.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cfloat>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <numbers>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "raster/program.h"
#include "raytrace/fp_mode.h"
#include "shading/shading.h"
#include "support/same_bits.h"

namespace {

using shadecheck::test_support::sameBits;

namespace sh = shadecheck::shading;
using glm::dvec3;
using glm::vec3;
using glm::vec4;
using shadecheck::raster::FormulaProbe;
using shadecheck::raster::ProbeKernel;

constexpr double kEps = 0x1p-24;  // float's unit roundoff

// ---------------------------------------------------------------------------------
// The double reference: the formula of shared/SCENE_LANGUAGE.md, with the conventions
// of docs/PRECISION.md sections 2 and 7.1, evaluated in double on the float inputs
// (widened). The guards of 7.1 (a cosine above 1 counts as 1, no pole in the
// attenuation, a light at the surface point adds nothing, radiance limited to 1e30) are
// never reached by the random inputs; the adversarial grids below go through them.
namespace ref {

constexpr double largestRadiance = 1e30;

double power(double c, double e) {
    if (e == 0.0) return 1.0;
    return c <= 0.0 ? 0.0 : std::pow(std::min(c, 1.0), e);
}
double attenuation(dvec3 k, double d) {
    const double denominator = k.x + k.y * d + k.z * d * d;
    return denominator < 1e-30 ? largestRadiance : 1.0 / denominator;
}
dvec3 limit(dvec3 radiance) { return glm::min(radiance, dvec3(largestRadiance)); }
dvec3 unit(dvec3 v) { return v / std::sqrt(glm::dot(v, v)); }
double spot(dvec3 direction, dvec3 toLight, double cosCutoff, double e) {
    const double c = glm::dot(-toLight, direction);
    return c < cosCutoff ? 0.0 : power(c, e);
}

struct Sample {
    dvec3 toLight{0.0};
    dvec3 intensity{0.0};
};
Sample point(dvec3 lightPosition, dvec3 color, dvec3 surface) {
    const dvec3 offset = lightPosition - surface;
    if (glm::dot(offset, offset) < 1e-36) return {};  // at the surface point: no light
    return {unit(offset), color};
}
Sample attenuatedPoint(dvec3 lightPosition, dvec3 color, dvec3 k, dvec3 surface) {
    Sample s = point(lightPosition, color, surface);
    s.intensity = limit(s.intensity * attenuation(k, glm::length(lightPosition - surface)));
    return s;
}
Sample spotLight(dvec3 position, dvec3 direction, double cosCutoff, double e, dvec3 color, dvec3 k,
                 dvec3 surface) {
    Sample s = attenuatedPoint(position, color, k, surface);
    s.intensity *= spot(direction, s.toLight, cosCutoff, e);
    return s;
}

struct Terms {
    dvec3 diffuse{0.0};
    dvec3 specular{0.0};
    double halfSquared = 4.0;  // |L + E|^2, to skip inputs at the guard's threshold
};
Terms blinnPhong(Sample light, dvec3 n, dvec3 toEye, dvec3 kd, dvec3 ks, double s) {
    Terms t;
    t.diffuse = limit(light.intensity * kd) * std::max(glm::dot(n, light.toLight), 0.0);
    const dvec3 sum = light.toLight + toEye;
    t.halfSquared = glm::dot(sum, sum);
    if (t.halfSquared < 1e-12) return t;
    t.specular = limit(light.intensity * ks) * power(glm::dot(n, unit(sum)), s);
    return t;
}

}  // namespace ref

// ---------------------------------------------------------------------------------
// Inputs from mt19937's raw bits only (no std:: distributions), so they are the same
// with any standard library.
class Draw {
public:
    explicit Draw(std::uint32_t seed) : engine(seed) {}
    double unit() { return static_cast<double>(engine() >> 8) * 0x1p-24; }          // [0, 1)
    float uniform(double lo, double hi) { return static_cast<float>(lo + (hi - lo) * unit()); }
    float logUniform(double lo, double hi) {
        return static_cast<float>(std::exp2(std::log2(lo) + (std::log2(hi) - std::log2(lo)) * unit()));
    }
    vec3 direction() {  // uniform on the sphere, rounded to float (so |v| is 1 within ulps)
        const double z = 2.0 * unit() - 1.0;
        const double phi = 2.0 * 3.14159265358979323846 * unit();
        const double r = std::sqrt(std::max(0.0, 1.0 - z * z));
        return vec3(static_cast<float>(r * std::cos(phi)), static_cast<float>(r * std::sin(phi)),
                    static_cast<float>(z));
    }
    vec3 color() { return vec3(uniform(0.0, 2.0), uniform(0.0, 2.0), uniform(0.0, 2.0)); }

private:
    std::mt19937 engine;
};

// Shininess (and spot exponent) bands: log-uniform within [lo, hi).
struct Band {
    const char* name;
    double lo, hi;
};
constexpr Band kBands[] = {{"[1,10)", 1.0, 10.0}, {"[10,100)", 10.0, 100.0}, {"[100,1000]", 100.0, 1000.0}};

// ---------------------------------------------------------------------------------
// Error measures.

// The spacing of floats at |x| (2^-149 below the normal floats).
double ulpAt(double x) {
    if (x == 0.0) return 0x1p-149;  // the smallest denormal's spacing
    int exponent = 0;
    std::frexp(std::abs(x), &exponent);  // |x| = m 2^exponent, m in [0.5, 1)
    return std::ldexp(1.0, std::max(exponent, -125) - 24);
}

// The worst case of one quantity over a run, with the input that produced it.
struct Worst {
    double value = 0.0;
    std::string where;
    void update(double v, const std::string& at) {
        if (v > value) {
            value = v;
            where = at;
        }
    }
};

std::string fmt(const char* format, double a, double b = 0, double c = 0, double d = 0) {
    char text[200];
    std::snprintf(text, sizeof text, format, a, b, c, d);
    return text;
}

void report(const std::string& what, const Worst& worst, const char* unit) {
    std::printf("[ measured ] %-44s %10.4g %-9s at %s\n", what.c_str(), worst.value, unit, worst.where.c_str());
}

// A kernel's text: GLSL's probeKernel with the body given.
ProbeKernel kernel(const char* name, int inputs, int outputs, const std::string& body) {
    return {name,
            "void probeKernel(vec4 inputs[PROBE_INPUTS], out vec4 outputs[PROBE_OUTPUTS]) {\n" + body + "\n}\n",
            inputs, outputs};
}

FormulaProbe& probe() {
    static FormulaProbe instance;  // one per test program: the GL context is process-wide anyway
    return instance;
}

// ---------------------------------------------------------------------------------
// max(c, 0)^e: cosinePower and specularLobe (the same function under two names).

// llvmpipe's pow(x, y) = exp2(y log2 x). Its log2 is accurate to a few ε in absolute
// terms near x = 1 and in relative terms elsewhere, so t = y log2 x is off by about
// y max(1, |log2 x|) ε, which exp2 turns into a relative error of the result of that
// size (times ln 2): the error grows with the exponent even where the result is near
// 1 (the highlight's peak), and with |t| = |log2 result| where it is small. Hence a
// bound in ulps of the result of  a + b max(y, |log2 result|).
// Measured: at most 5 + 1.87 max(y, |log2 result|) ulps (1700 ulps at y = 937 with the
// result 0.992, 57 ulps at y = 9 with the result 3e-25); the constants are twice that.
constexpr double kPowUlpsBase = 10.0;
constexpr double kPowUlpsPerUnit = 4.0;

double powBoundUlps(double exponent, double result) {
    return kPowUlpsBase + kPowUlpsPerUnit * std::max(exponent, std::abs(std::log2(result)));
}

// One record (c, e): outputs (cosinePower(c, e), specularLobe(c, e)).
ProbeKernel powerKernel() {
    return kernel("cosinePower", 1, 1,
                  "outputs[0] = vec4(cosinePower(inputs[0].x, inputs[0].y),\n"
                  "                  specularLobe(inputs[0].x, inputs[0].y), 0.0f, 0.0f);");
}

TEST(RasterProbe, PowerMatchesReference) {
    const ProbeKernel k = powerKernel();
    Draw draw(167);
    std::vector<vec4> inputs;
    std::vector<int> bandOf;
    for (int b = 0; b < 3; ++b) {
        for (int i = 0; i < 40000; ++i) {
            const float e = draw.logUniform(kBands[b].lo, kBands[b].hi);
            // Cosines where the result is a normal float: c >= 2^(-126 / e), plus the
            // neighbourhood of 1, where highlights live.
            const double floor = std::exp2(-125.0 / e);
            const float c = (i % 2 == 0) ? draw.uniform(floor, 1.0)
                                         : static_cast<float>(1.0 - draw.logUniform(1e-7, 1.0 - floor));
            inputs.push_back(vec4(c, e, 0.0f, 0.0f));
            bandOf.push_back(b);
        }
    }
    const std::vector<vec4> gl = probe().evaluate(k, inputs);
    ASSERT_EQ(gl.size(), inputs.size());

    Worst glUlps[3], cppUlps[3], glRel[3], glVsCpp[3];
    Worst glExcess;  // the largest share of the bound used
    for (std::size_t i = 0; i < inputs.size(); ++i) {
        const float c = inputs[i].x, e = inputs[i].y;
        const int b = bandOf[i];
        const double exact = ref::power(c, e);
        if (exact < FLT_MIN) continue;  // below normal floats (llvmpipe flushes them)
        const float cpp = sh::cosinePower(c, e);
        const std::string at = fmt("c = %.9g, e = %.6g", c, e);
        ASSERT_TRUE(sameBits(gl[i].x, gl[i].y)) << "specularLobe differs from cosinePower at " << at;
        const double ulp = ulpAt(exact);
        const double glError = std::abs(gl[i].x - exact) / ulp;
        glUlps[b].update(glError, at);
        cppUlps[b].update(std::abs(cpp - exact) / ulp, at);
        glRel[b].update(std::abs(gl[i].x - exact) / exact, at);
        glVsCpp[b].update(std::abs(gl[i].x - cpp) / ulp, at);
        const double bound = powBoundUlps(e, exact);
        glExcess.update(glError / bound, at);
        EXPECT_LE(glError, bound) << "GLSL cosinePower at " << at << ": " << gl[i].x << " vs " << exact;
    }
    for (int b = 0; b < 3; ++b) {
        const std::string band = std::string(" e in ") + kBands[b].name;
        report("cosinePower GLSL vs double," + band, glUlps[b], "ulp");
        report("cosinePower GLSL vs double," + band, glRel[b], "relative");
        report("cosinePower C++ vs double," + band, cppUlps[b], "ulp");
        report("cosinePower GLSL vs C++," + band, glVsCpp[b], "ulp");
    }
    report("cosinePower share of the GLSL bound used", glExcess, "");
}

// The conventions of docs/PRECISION.md section 2 hold exactly in GLSL, as in C++.
TEST(RasterProbe, PowerEdgeCasesAreExact) {
    const ProbeKernel k = powerKernel();
    const float cosines[] = {-1.0f, -0.5f, -FLT_MIN, -0.0f, 0.0f, FLT_MIN, 1e-30f, 1e-10f, 1e-3f, 0.5f, 1.0f};
    const float exponents[] = {0.0f, 0.5f, 1.0f, 2.0f, 10.0f, 100.0f, 128.0f, 256.0f, 1000.0f};
    std::vector<vec4> inputs;
    for (float c : cosines)
        for (float e : exponents) inputs.push_back(vec4(c, e, 0.0f, 0.0f));
    const std::vector<vec4> gl = probe().evaluate(k, inputs);
    for (std::size_t i = 0; i < inputs.size(); ++i) {
        const float c = inputs[i].x, e = inputs[i].y;
        const std::string at = fmt("c = %.9g, e = %g", c, e);
        if (e == 0.0f) {
            EXPECT_EQ(gl[i].x, 1.0f) << "x^0 = 1 at " << at;
        } else if (c <= 0.0f) {
            EXPECT_TRUE(sameBits(gl[i].x, 0.0f)) << "max(c, 0)^e = +0 for c <= 0 at " << at << ": " << gl[i].x;
        } else if (c == 1.0f) {
            EXPECT_EQ(gl[i].x, 1.0f) << "1^e = 1 at " << at;
        } else {
            const double exact = ref::power(c, e);
            if (exact >= FLT_MIN) {
                EXPECT_LE(std::abs(gl[i].x - exact) / ulpAt(exact), powBoundUlps(e, exact))
                    << at;
            } else {
                // Below normal floats llvmpipe flushes to zero; never anything larger.
                EXPECT_LE(gl[i].x, FLT_MIN) << at;
            }
        }
    }
}

// ---------------------------------------------------------------------------------
// Inputs for the light functions: surface points in [-10, 10]^3, lights 1e-3 to 1e3
// away (log-uniform) in a uniform direction, attenuation c0 in [0.1, 2], c1, c2 in
// [0, 1] (c0 > 0 keeps 1 / (c0 + ...) finite at every distance).
struct LightInput {
    vec3 surface, light, color, attenuation;
};
LightInput drawLightInput(Draw& draw) {
    LightInput in;
    in.surface = vec3(draw.uniform(-10, 10), draw.uniform(-10, 10), draw.uniform(-10, 10));
    const float distance = draw.logUniform(1e-3, 1e3);
    in.light = in.surface + distance * draw.direction();
    in.color = draw.color();
    in.attenuation = vec3(draw.uniform(0.1, 2.0), draw.uniform(0.0, 1.0), draw.uniform(0.0, 1.0));
    return in;
}
vec4 v4(vec3 v, float w = 0.0f) { return vec4(v, w); }
dvec3 wide(vec3 v) { return dvec3(v); }
dvec3 wide(vec4 v) { return dvec3(v.x, v.y, v.z); }

// The largest component error of a vector result, in units of ε times the largest
// component of the reference (for unit vectors: absolute error in ε).
double vectorError(vec4 result, dvec3 exact) {
    const double scale = std::max({std::abs(exact.x), std::abs(exact.y), std::abs(exact.z)});
    const dvec3 d = glm::abs(wide(result) - exact);
    return std::max({d.x, d.y, d.z}) / (scale * kEps);
}
double vectorError(vec3 result, dvec3 exact) { return vectorError(v4(result), exact); }

// quadraticAttenuation, pointLight and attenuatedPointLight: rounding only (a
// subtraction, a length or normalize, a few products, one division), so a bound of a
// few ε that does not grow with anything.
constexpr double kDirectionEps = 8.0;     // toLight, component error / ε
constexpr double kAttenuationEps = 16.0;  // 1 / (c0 + c1 d + c2 d^2), relative / ε

// One record (light position, d), color, surface point, attenuation: outputs
// pointLight's toLight with quadraticAttenuation(attenuation, d), its intensity with
// lightDistance, and attenuatedPointLight's toLight and intensity.
ProbeKernel lightSampleKernel() {
    return kernel("lightSamples", 4, 4,
                  "LightSample p = pointLight(inputs[0].xyz, inputs[1].xyz, inputs[2].xyz);\n"
                  "LightSample a = attenuatedPointLight(inputs[0].xyz, inputs[1].xyz, inputs[3].xyz,\n"
                  "                                     inputs[2].xyz);\n"
                  "outputs[0] = vec4(p.toLight, quadraticAttenuation(inputs[3].xyz, inputs[0].w));\n"
                  "outputs[1] = vec4(p.intensity, lightDistance(inputs[0].xyz, inputs[2].xyz));\n"
                  "outputs[2] = vec4(a.toLight, 0.0f);\n"
                  "outputs[3] = vec4(a.intensity, 0.0f);");
}

TEST(RasterProbe, LightSamplesMatchReference) {
    const ProbeKernel k = lightSampleKernel();
    Draw draw(3);
    std::vector<LightInput> cases;
    std::vector<vec4> inputs;
    for (int i = 0; i < 100000; ++i) {
        const LightInput in = drawLightInput(draw);
        cases.push_back(in);
        const float d = draw.logUniform(1e-3, 1e3);  // quadraticAttenuation's own distance
        inputs.insert(inputs.end(), {v4(in.light, d), v4(in.color), v4(in.surface), v4(in.attenuation)});
    }
    const std::vector<vec4> gl = probe().evaluate(k, inputs);
    Worst glDirection, cppDirection, glAtten, cppAtten, glIntensity, cppIntensity;
    for (std::size_t i = 0; i < cases.size(); ++i) {
        const LightInput& in = cases[i];
        const float d = inputs[4 * i].w;
        const std::string at = fmt("|light - surface| = %.4g, d = %.4g", glm::length(wide(in.light) - wide(in.surface)), d);
        const ref::Sample p = ref::point(wide(in.light), wide(in.color), wide(in.surface));
        const ref::Sample a = ref::attenuatedPoint(wide(in.light), wide(in.color), wide(in.attenuation), wide(in.surface));
        const double atten = ref::attenuation(wide(in.attenuation), d);
        const sh::LightSample cp = sh::pointLight(in.light, in.color, in.surface);
        const sh::LightSample ca = sh::attenuatedPointLight(in.light, in.color, in.attenuation, in.surface);

        // pointLight passes the color through unchanged, in both compilers.
        EXPECT_TRUE(sameBits(gl[4 * i + 1].x, in.color.x) && sameBits(gl[4 * i + 1].y, in.color.y) &&
                    sameBits(gl[4 * i + 1].z, in.color.z)) << at;
        // The two functions compute the same direction the same way.
        EXPECT_TRUE(sameBits(gl[4 * i].x, gl[4 * i + 2].x) && sameBits(gl[4 * i].y, gl[4 * i + 2].y) &&
                    sameBits(gl[4 * i].z, gl[4 * i + 2].z)) << at;
        const double gd = vectorError(gl[4 * i], p.toLight);
        glDirection.update(gd, at);
        cppDirection.update(vectorError(cp.toLight, p.toLight), at);
        EXPECT_LE(gd, kDirectionEps) << "toLight at " << at;

        const double ga = std::abs(gl[4 * i].w - atten) / (atten * kEps);
        glAtten.update(ga, at);
        cppAtten.update(std::abs(sh::quadraticAttenuation(in.attenuation, d) - atten) / (atten * kEps), at);
        EXPECT_LE(ga, kAttenuationEps) << "quadraticAttenuation at " << at;

        const double gi = vectorError(gl[4 * i + 3], a.intensity);
        glIntensity.update(gi, at);
        cppIntensity.update(vectorError(ca.intensity, a.intensity), at);
        EXPECT_LE(gi, kAttenuationEps) << "attenuatedPointLight intensity at " << at;
    }
    report("pointLight toLight GLSL vs double", glDirection, "eps");
    report("pointLight toLight C++ vs double", cppDirection, "eps");
    report("quadraticAttenuation GLSL vs double", glAtten, "eps rel");
    report("quadraticAttenuation C++ vs double", cppAtten, "eps rel");
    report("attenuatedPointLight intensity GLSL vs double", glIntensity, "eps rel");
    report("attenuatedPointLight intensity C++ vs double", cppIntensity, "eps rel");
}

// spotFalloff and spotLight. c = -L.D is a rounded dot product (within a few ε), then
// c^e: the pow bound plus e times c's error (relative to c), which is how far a
// rounding of c moves the power. Points within 1e-5 of the cutoff are left out: there
// either side is right (docs/PRECISION.md section 2), and the edge-case test below
// checks the cutoff itself.
constexpr double kCosineEps = 4.0;  // c = -L.D, absolute error / ε

double spotBoundUlps(double e, double c, double result) {
    return powBoundUlps(e, result) + 2.0 * e * kCosineEps / c;  // 2: ulps are up to 2ε relative
}

TEST(RasterProbe, SpotMatchesReference) {
    const ProbeKernel k = kernel("spot", 5, 2,
                                 "outputs[0] = vec4(spotFalloff(inputs[1].xyz, inputs[4].xyz, inputs[0].w, inputs[1].w));\n"
                                 "LightSample s = spotLight(inputs[0].xyz, inputs[1].xyz, inputs[0].w, inputs[1].w,\n"
                                 "                          inputs[2].xyz, inputs[3].xyz, inputs[4].xyz);\n"
                                 "outputs[1] = vec4(s.intensity, 0.0f);");
    Draw draw(29);
    struct Case {
        LightInput in;
        vec3 direction, toLightForFalloff;
        float cosCutoff, exponent;
        int band;
    };
    std::vector<Case> cases;
    std::vector<vec4> inputs;
    for (int b = 0; b < 3; ++b) {
        for (int i = 0; i < 30000; ++i) {
            Case c;
            c.in = drawLightInput(draw);
            c.band = b;
            c.exponent = draw.logUniform(kBands[b].lo, kBands[b].hi);
            c.cosCutoff = static_cast<float>(std::cos(draw.unit() * 1.5707963267948966));
            // The spot points from the light at the surface, off by up to about 60
            // degrees, so both lit and dark sides of the cutoff occur.
            const vec3 towardsSurface = glm::normalize(c.in.surface - c.in.light);
            c.direction = glm::normalize(towardsSurface + draw.uniform(0.0, 1.0) * draw.direction());
            c.toLightForFalloff = draw.direction();
            cases.push_back(c);
            inputs.insert(inputs.end(), {v4(c.in.light, c.cosCutoff), v4(c.direction, c.exponent), v4(c.in.color),
                                         v4(c.in.attenuation), v4(c.toLightForFalloff)});
        }
    }
    // spotFalloff reads toLight from inputs[4] and spotLight the surface point from the
    // same slot: one kernel, two uses of one vec3 (a direction for the first, a point
    // for the second), each checked against its own reference below.
    const std::vector<vec4> gl = probe().evaluate(k, inputs);
    Worst glFalloff[3], cppFalloff[3], glFalloffVsCpp[3], glSpot[3], cppSpot[3], glSpotVsCpp[3];
    int skipped = 0;
    for (std::size_t i = 0; i < cases.size(); ++i) {
        const Case& c = cases[i];
        const double e = c.exponent;
        // spotFalloff with toLight = inputs[4] (a unit direction).
        const dvec3 toLight = wide(c.toLightForFalloff);
        const double cosine = glm::dot(-toLight, wide(c.direction));
        const std::string at = fmt("c = %.9g, cutoff = %.9g, e = %.6g", cosine, c.cosCutoff, e);
        if (std::abs(cosine - c.cosCutoff) > 1e-5) {
            const double exact = ref::spot(wide(c.direction), toLight, c.cosCutoff, e);
            const float cpp = sh::spotFalloff(c.direction, c.toLightForFalloff, c.cosCutoff, c.exponent);
            if (exact == 0.0) {
                EXPECT_TRUE(sameBits(gl[2 * i].x, 0.0f)) << "outside the cone at " << at;
            } else if (exact >= FLT_MIN) {
                const double ulp = ulpAt(exact);
                const double error = std::abs(gl[2 * i].x - exact) / ulp;
                glFalloff[c.band].update(error, at);
                cppFalloff[c.band].update(std::abs(cpp - exact) / ulp, at);
                glFalloffVsCpp[c.band].update(std::abs(gl[2 * i].x - cpp) / ulp, at);
                EXPECT_LE(error, spotBoundUlps(e, cosine, exact)) << "spotFalloff at " << at;
            }
        } else {
            ++skipped;
        }
        // spotLight with the surface point inputs[4].
        const vec3 surface = c.toLightForFalloff;
        const ref::Sample r = ref::spotLight(wide(c.in.light), wide(c.direction), c.cosCutoff, e, wide(c.in.color),
                                             wide(c.in.attenuation), wide(surface));
        const double spotCosine = glm::dot(-r.toLight, wide(c.direction));
        if (std::abs(spotCosine - c.cosCutoff) <= 1e-5) continue;
        const std::string spotAt = fmt("c = %.9g, cutoff = %.9g, e = %.6g", spotCosine, c.cosCutoff, e);
        const double largest = std::max({r.intensity.x, r.intensity.y, r.intensity.z});
        if (largest == 0.0) {
            EXPECT_EQ(gl[2 * i + 1].x + gl[2 * i + 1].y + gl[2 * i + 1].z, 0.0f) << "dark spot at " << spotAt;
            continue;
        }
        if (largest < 1e-30) continue;
        const sh::LightSample cs = sh::spotLight(c.in.light, c.direction, c.cosCutoff, c.exponent, c.in.color,
                                                 c.in.attenuation, surface);
        // Relative error in ε: the spot factor's bound (ulps, up to 2ε each) plus the
        // attenuated intensity's.
        const double error = vectorError(gl[2 * i + 1], r.intensity);
        glSpot[c.band].update(error, spotAt);
        cppSpot[c.band].update(vectorError(cs.intensity, r.intensity), spotAt);
        glSpotVsCpp[c.band].update(vectorError(gl[2 * i + 1], wide(cs.intensity)), spotAt);
        const double spotFactor = ref::spot(wide(c.direction), r.toLight, c.cosCutoff, e);
        EXPECT_LE(error, 2.0 * spotBoundUlps(e, spotCosine, spotFactor) + kAttenuationEps) << "spotLight at " << spotAt;
    }
    for (int b = 0; b < 3; ++b) {
        const std::string band = std::string(", e in ") + kBands[b].name;
        report("spotFalloff GLSL vs double" + band, glFalloff[b], "ulp");
        report("spotFalloff C++ vs double" + band, cppFalloff[b], "ulp");
        report("spotFalloff GLSL vs C++" + band, glFalloffVsCpp[b], "ulp");
        report("spotLight intensity GLSL vs double" + band, glSpot[b], "eps rel");
        report("spotLight intensity C++ vs double" + band, cppSpot[b], "eps rel");
        report("spotLight intensity GLSL vs C++" + band, glSpotVsCpp[b], "eps rel");
    }
    std::printf("[ measured ] spotFalloff: %d of %zu points within 1e-5 of the cutoff left out\n", skipped, cases.size());
}

// blinnPhong. Diffuse: I kd max(N.L, 0), a dot product and two products: a few ε of
// the term's scale A = I kd. Specular: I ks max(N.H, 0)^s with H = normalize(L + E):
// N.H is within δ = kCosineEps (1 + 1/|L+E|) ε (the 1/|L+E| because an error of L or E
// turns H by that much more when L + E is short), so the lobe is off by s δ / N.H
// relative, on top of pow's own error; both are relative to the lobe, in units of
// A = I ks. Cases with |L + E| < 1e-3 are left out (there δ is no longer small: the
// direction of H is mostly rounding; docs/PRECISION.md section 2).
constexpr double kDiffuseEps = 8.0;

// In ε of A: pow's bound in ulps (an ulp is at most 2ε of the value), plus the
// conditioning s δ / N.H, both times the lobe, plus 4ε for the two products. A lobe
// below the normal floats (flushed to 0 by llvmpipe) is within 4ε of A of 0.
double specularBoundEps(double s, double nDotH, double halfLength, double lobe) {
    if (lobe < FLT_MIN) return 4.0;
    const double delta = kCosineEps * (1.0 + 1.0 / halfLength);
    return lobe * (2.0 * powBoundUlps(s, lobe) + s * delta / nDotH) + 4.0;
}

struct ShadingCase {
    vec3 toLight, intensity, normal, toEye, kd, ks;
    float shininess;
    int band;
};

ShadingCase drawShadingCase(Draw& draw, int band) {
    ShadingCase c;
    c.band = band;
    c.shininess = draw.logUniform(kBands[band].lo, kBands[band].hi);
    c.toLight = draw.direction();
    c.toEye = draw.direction();
    c.intensity = draw.color();
    c.kd = draw.color() * 0.5f;
    c.ks = draw.color() * 0.5f;
    const vec3 half = glm::normalize(c.toLight + c.toEye);
    // Half the normals within a few lobe widths of H (where highlights are), the
    // others anywhere.
    if (draw.unit() < 0.5) {
        const float spread = static_cast<float>(3.0 / std::sqrt(static_cast<double>(c.shininess)));
        c.normal = glm::normalize(half + draw.uniform(0.0, spread) * draw.direction());
    } else {
        c.normal = draw.direction();
    }
    return c;
}

const char* kBlinnPhongKernel =
    "LightSample light;\n"
    "light.toLight = inputs[0].xyz;\n"
    "light.intensity = inputs[1].xyz;\n"
    "LightTerms t = blinnPhong(light, inputs[2].xyz, inputs[3].xyz, inputs[4].xyz, inputs[5].xyz, inputs[0].w);\n"
    "outputs[0] = vec4(t.diffuse, 0.0f);\n"
    "outputs[1] = vec4(t.specular, 0.0f);";

std::vector<vec4> shadingInputs(const std::vector<ShadingCase>& cases) {
    std::vector<vec4> inputs;
    for (const ShadingCase& c : cases) {
        inputs.insert(inputs.end(), {v4(c.toLight, c.shininess), v4(c.intensity), v4(c.normal), v4(c.toEye),
                                     v4(c.kd), v4(c.ks)});
    }
    return inputs;
}

TEST(RasterProbe, BlinnPhongMatchesReference) {
    const ProbeKernel k = kernel("blinnPhong", 6, 2, kBlinnPhongKernel);
    Draw draw(5);
    std::vector<ShadingCase> cases;
    for (int b = 0; b < 3; ++b)
        for (int i = 0; i < 40000; ++i) cases.push_back(drawShadingCase(draw, b));
    const std::vector<vec4> gl = probe().evaluate(k, shadingInputs(cases));

    Worst glDiffuse, cppDiffuse, glDiffuseVsCpp, glSpec[3], cppSpec[3], glSpecVsCpp[3], share[3];
    for (std::size_t i = 0; i < cases.size(); ++i) {
        const ShadingCase& c = cases[i];
        const ref::Sample light{wide(c.toLight), wide(c.intensity)};
        const ref::Terms r = ref::blinnPhong(light, wide(c.normal), wide(c.toEye), wide(c.kd), wide(c.ks), c.shininess);
        const double halfLength = std::sqrt(r.halfSquared);
        if (halfLength < 1e-3) continue;
        const dvec3 h = (wide(c.toLight) + wide(c.toEye)) / halfLength;
        const double nDotH = glm::dot(wide(c.normal), h);
        const double lobe = ref::power(nDotH, c.shininess);
        sh::LightSample cl;
        cl.toLight = c.toLight;
        cl.intensity = c.intensity;
        const sh::LightTerms ct = sh::blinnPhong(cl, c.normal, c.toEye, c.kd, c.ks, c.shininess);
        const std::string at = fmt("s = %.6g, N.H = %.9g, |L+E| = %.3g", c.shininess, nDotH, halfLength);
        for (int ch = 0; ch < 3; ++ch) {
            const double ad = static_cast<double>(c.intensity[ch]) * c.kd[ch];
            const double as = static_cast<double>(c.intensity[ch]) * c.ks[ch];
            if (ad > 0.0) {
                const double e = std::abs(gl[2 * i][ch] - r.diffuse[ch]) / (ad * kEps);
                glDiffuse.update(e, at);
                cppDiffuse.update(std::abs(ct.diffuse[ch] - r.diffuse[ch]) / (ad * kEps), at);
                glDiffuseVsCpp.update(std::abs(gl[2 * i][ch] - ct.diffuse[ch]) / (ad * kEps), at);
                EXPECT_LE(e, kDiffuseEps) << "diffuse at " << at;
            }
            if (as > 0.0 && nDotH > 0.0) {
                const double e = std::abs(gl[2 * i + 1][ch] - r.specular[ch]) / (as * kEps);
                const double bound = specularBoundEps(c.shininess, nDotH, halfLength, lobe);
                glSpec[c.band].update(e * kEps, at);
                cppSpec[c.band].update(std::abs(ct.specular[ch] - r.specular[ch]) / as, at);
                glSpecVsCpp[c.band].update(std::abs(gl[2 * i + 1][ch] - ct.specular[ch]) / as, at);
                share[c.band].update(e / bound, at);
                EXPECT_LE(e, bound) << "specular at " << at << ": " << gl[2 * i + 1][ch] << " vs " << r.specular[ch];
            }
        }
    }
    report("blinnPhong diffuse GLSL vs double", glDiffuse, "eps of A");
    report("blinnPhong diffuse C++ vs double", cppDiffuse, "eps of A");
    report("blinnPhong diffuse GLSL vs C++", glDiffuseVsCpp, "eps of A");
    for (int b = 0; b < 3; ++b) {
        const std::string band = std::string(", s in ") + kBands[b].name;
        report("blinnPhong specular GLSL vs double" + band, glSpec[b], "of A");
        report("blinnPhong specular C++ vs double" + band, cppSpec[b], "of A");
        report("blinnPhong specular GLSL vs C++" + band, glSpecVsCpp[b], "of A");
        report("blinnPhong specular share of the bound" + band, share[b], "");
    }
}

// Where the formula is only additions and copies (directionalLight, noLight, addTerms,
// shadedColor) and at the conventions of docs/PRECISION.md section 2 (s = 0: the lobe
// is exactly 1; L = -E: no half vector, specular 0), llvmpipe and C++ round the same
// operations the same way (IEEE, no FMA, no reassociation): bit-identical.
TEST(RasterProbe, SumsCopiesAndConventionsAreBitIdentical) {
    const ProbeKernel sums = kernel("sums", 4, 2,
                                    "LightSample d = directionalLight(inputs[0].xyz, inputs[1].xyz);\n"
                                    "LightTerms a = noLight();\n"
                                    "LightTerms b;\n"
                                    "b.diffuse = inputs[2].xyz;\n"
                                    "b.specular = inputs[3].xyz;\n"
                                    "LightTerms t = addTerms(addTerms(a, b), b);\n"
                                    "outputs[0] = vec4(shadedColor(inputs[0].xyz, inputs[1].xyz, t), d.toLight.x);\n"
                                    "outputs[1] = vec4(d.intensity, 0.0f);");
    Draw draw(11);
    std::vector<vec4> inputs;
    for (int i = 0; i < 20000; ++i) {
        inputs.insert(inputs.end(), {v4(draw.color()), v4(draw.color()), v4(draw.color()), v4(draw.color())});
    }
    const std::vector<vec4> gl = probe().evaluate(sums, inputs);
    int differing = 0;
    for (std::size_t i = 0; i < inputs.size() / 4; ++i) {
        const vec3 x = inputs[4 * i], y = inputs[4 * i + 1];
        sh::LightTerms b;
        b.diffuse = inputs[4 * i + 2];
        b.specular = inputs[4 * i + 3];
        const sh::LightTerms t = sh::addTerms(sh::addTerms(sh::noLight(), b), b);
        const vec3 color = sh::shadedColor(x, y, t);
        for (int ch = 0; ch < 3; ++ch) {
            if (!sameBits(gl[2 * i][ch], color[ch]) || !sameBits(gl[2 * i + 1][ch], y[ch])) ++differing;
        }
        if (!sameBits(gl[2 * i].w, x.x)) ++differing;
    }
    EXPECT_EQ(differing, 0) << "sums or copies differ between GLSL and C++";

    // s = 0 and L = -E, through blinnPhong.
    std::vector<ShadingCase> cases;
    for (int i = 0; i < 1000; ++i) {
        ShadingCase c = drawShadingCase(draw, 0);
        c.shininess = 0.0f;
        if (i % 2 == 1) c.toEye = -c.toLight;
        cases.push_back(c);
    }
    const std::vector<vec4> out = probe().evaluate(kernel("blinnPhong", 6, 2, kBlinnPhongKernel), shadingInputs(cases));
    for (std::size_t i = 0; i < cases.size(); ++i) {
        const ShadingCase& c = cases[i];
        sh::LightSample cl;
        cl.toLight = c.toLight;
        cl.intensity = c.intensity;
        const sh::LightTerms ct = sh::blinnPhong(cl, c.normal, c.toEye, c.kd, c.ks, c.shininess);
        for (int ch = 0; ch < 3; ++ch) {
            EXPECT_TRUE(sameBits(out[2 * i + 1][ch], ct.specular[ch]))
                << (i % 2 ? "L = -E" : "s = 0") << ": " << out[2 * i + 1][ch] << " vs " << ct.specular[ch];
        }
        if (i % 2 == 1) {
            EXPECT_EQ(out[2 * i + 1].x + out[2 * i + 1].y + out[2 * i + 1].z, 0.0f);
        }
    }
}

// The guards of docs/PRECISION.md section 7 hold in GLSL as in C++: a light at the
// surface point adds nothing, the attenuation has no pole, radiance is limited to
// largestRadiance (1e30) instead of overflowing, a cosine above 1 counts as 1. Each
// case below was NaN or infinite in GLSL before its guard (llvmpipe: normalize(0) =
// NaN, 1/0 = inf, inf * 0 = NaN, exp2(log2(1 + 1.2e-7) * 1e9) = inf). Where the
// arithmetic is exact (zeros, the limit, products of powers of two, axis-aligned
// vectors) the two compilers give the same bits; elsewhere GLSL is finite and close.
bool finite4(vec4 v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z) && std::isfinite(v.w); }

TEST(RasterProbe, GuardsHoldInGlslAsInCxx) {
    const float big = FLT_MAX;
    const float limit = sh::largestRadiance;

    // Light samples: light position, surface point, color, attenuation.
    const ProbeKernel lights = kernel("lightGuards", 4, 7,
                                      "vec3 l = inputs[0].xyz, p = inputs[1].xyz, c = inputs[2].xyz, k = inputs[3].xyz;\n"
                                      "LightSample plain = pointLight(l, c, p);\n"
                                      "LightSample att = attenuatedPointLight(l, c, k, p);\n"
                                      "LightSample spot = spotLight(l, vec3(0.0f, 0.0f, -1.0f), -1.0f, 2.0f, c, k, p);\n"
                                      "LightTerms t = blinnPhong(att, vec3(0.0f, 0.0f, 1.0f), vec3(0.0f, 0.0f, 1.0f),\n"
                                      "                          vec3(1.0f), vec3(1.0f), 10.0f);\n"
                                      "outputs[0] = vec4(plain.toLight, 0.0f);\n"
                                      "outputs[1] = vec4(plain.intensity, 0.0f);\n"
                                      "outputs[2] = vec4(att.toLight, 0.0f);\n"
                                      "outputs[3] = vec4(att.intensity, 0.0f);\n"
                                      "outputs[4] = vec4(spot.intensity, 0.0f);\n"
                                      "outputs[5] = vec4(t.diffuse, 0.0f);\n"
                                      "outputs[6] = vec4(t.specular, 0.0f);");
    struct LightCase {
        vec3 light, surface, color, attenuation;
        bool atPoint;  // closer than 1e-18: everything 0
    };
    const vec3 p(0.25f, -0.5f, -3.0f);
    const vec3 white(1.0f), hot(big);
    const vec3 inverseSquare(0.0f, 0.0f, 1.0f), inverseLinear(0.0f, 1.0f, 0.0f), tinyC0(1e-30f, 0.0f, 1.0f);
    std::vector<LightCase> cases;
    for (const vec3 k : {vec3(1.0f, 0.0f, 0.0f), inverseSquare, inverseLinear, tinyC0}) {
        for (const vec3 color : {white, hot}) {
            cases.push_back({p, p, color, k, true});
            cases.push_back({p + vec3(1e-19f, 0.0f, 0.0f), p, color, k, true});
            cases.push_back({vec3(0.0f), vec3(0.0f), color, k, true});
            cases.push_back({vec3(0.0f, 0.0f, 1e-20f), vec3(0.0f), color, k, true});
            cases.push_back({vec3(0.0f, 0.0f, 1e-17f), vec3(0.0f), color, k, false});
            cases.push_back({vec3(0.0f, 0.0f, 1e-3f), vec3(0.0f), color, k, false});
            // Farther than 1e18: the squared distance overflows from 1.8e19 on.
            cases.push_back({vec3(1e30f, 0.0f, 1e30f), p, color, k, false});
            cases.push_back({vec3(0.0f, 3e19f, 0.0f), p, color, k, false});
        }
    }
    std::vector<vec4> inputs;
    for (const LightCase& c : cases)
        inputs.insert(inputs.end(), {v4(c.light), v4(c.surface), v4(c.color), v4(c.attenuation)});
    const std::vector<vec4> gl = probe().evaluate(lights, inputs);
    for (std::size_t i = 0; i < cases.size(); ++i) {
        const LightCase& c = cases[i];
        const std::string at = fmt("light - surface = (%g, %g, %g), c0 = %g", c.light.x - c.surface.x,
                                   c.light.y - c.surface.y, c.light.z - c.surface.z, c.attenuation.x) +
                               fmt(", color %g", c.color.x);
        for (int o = 0; o < 7; ++o) EXPECT_TRUE(finite4(gl[7 * i + o])) << "output " << o << " at " << at;
        const sh::LightSample att = sh::attenuatedPointLight(c.light, c.color, c.attenuation, c.surface);
        if (c.atPoint) {
            for (int o = 0; o < 7; ++o) EXPECT_EQ(gl[7 * i + o], vec4(0.0f)) << "output " << o << " at " << at;
            EXPECT_EQ(att.intensity, vec3(0.0f)) << at;
            continue;
        }
        // L is the direction to the light to normalize's rounding (llvmpipe gives
        // 1 - 6e-8 for some lengths); straight above the point N.L = L.z.
        EXPECT_LE(vectorError(gl[7 * i], ref::unit(wide(c.light) - wide(c.surface))), kDirectionEps) << at;
        EXPECT_LE(vectorError(gl[7 * i + 2], ref::unit(wide(c.light) - wide(c.surface))), kDirectionEps) << at;
        if (c.light.x != 0.0f || c.light.y != 0.0f) {
            // A far light: its attenuated intensity as in C++ (0 for c1 or c2 > 0 at
            // 1e30, 1/c0 without them), never NaN.
            for (int ch = 0; ch < 3; ++ch) {
                EXPECT_NEAR(gl[7 * i + 3][ch], att.intensity[ch], 8.0 * kEps * att.intensity[ch]) << at;
            }
            continue;
        }
        EXPECT_EQ(vec3(gl[7 * i + 1]), c.color) << at;
        for (int ch = 0; ch < 3; ++ch) {
            // The attenuated intensity (limited) and the diffuse term, within a few ε of C++.
            EXPECT_LE(gl[7 * i + 3][ch], limit) << at;
            EXPECT_NEAR(gl[7 * i + 3][ch], att.intensity[ch], 8.0 * kEps * att.intensity[ch]) << at;
            EXPECT_NEAR(gl[7 * i + 5][ch], att.intensity[ch], 8.0 * kEps * att.intensity[ch]) << at;
        }
    }

    // Radiance: huge intensities and materials through blinnPhong, addTerms and
    // shadedColor, with axis-aligned vectors (N.L exactly 1 or 0).
    const ProbeKernel radiance = kernel("radianceGuards", 6, 5,
                                        "LightSample light;\n"
                                        "light.toLight = inputs[0].xyz;\n"
                                        "light.intensity = inputs[1].xyz;\n"
                                        "LightTerms t = blinnPhong(light, vec3(0.0f, 0.0f, 1.0f), inputs[0].xyz,\n"
                                        "                          inputs[2].xyz, inputs[3].xyz, inputs[0].w);\n"
                                        "LightTerms sum = addTerms(addTerms(t, t), t);\n"
                                        "outputs[0] = vec4(t.diffuse, 0.0f);\n"
                                        "outputs[1] = vec4(t.specular, 0.0f);\n"
                                        "outputs[2] = vec4(sum.diffuse, 0.0f);\n"
                                        "outputs[3] = vec4(sum.specular, 0.0f);\n"
                                        "outputs[4] = vec4(shadedColor(inputs[4].xyz, inputs[5].xyz, sum), 0.0f);");
    struct RadianceCase {
        vec3 toLight, intensity, kd, ks, ambient, emission;
        float shininess;
    };
    const vec3 up(0.0f, 0.0f, 1.0f), side(1.0f, 0.0f, 0.0f);
    const std::vector<RadianceCase> radianceCases = {
        {up, hot, vec3(10.0f, 0.0f, 1.0f), vec3(0.0f, 10.0f, 1.0f), vec3(big), vec3(big), 10.0f},
        {side, hot, vec3(10.0f, 0.0f, 1.0f), vec3(0.0f, 10.0f, 1.0f), vec3(0.0f), vec3(big), 0.0f},
        {up, vec3(1e29f), vec3(2.0f), vec3(4.0f), vec3(1e29f), vec3(0.0f), 0.0f},
        {up, vec3(0.5f), vec3(0.25f), vec3(0.5f), vec3(0.125f), vec3(0.0f), 0.0f},
    };
    inputs.clear();
    for (const RadianceCase& c : radianceCases)
        inputs.insert(inputs.end(), {v4(c.toLight, c.shininess), v4(c.intensity), v4(c.kd), v4(c.ks),
                                     v4(c.ambient), v4(c.emission)});
    const std::vector<vec4> out = probe().evaluate(radiance, inputs);
    for (std::size_t i = 0; i < radianceCases.size(); ++i) {
        const RadianceCase& c = radianceCases[i];
        sh::LightSample light;
        light.toLight = c.toLight;
        light.intensity = c.intensity;
        const sh::LightTerms t = sh::blinnPhong(light, up, c.toLight, c.kd, c.ks, c.shininess);
        const sh::LightTerms sum = sh::addTerms(sh::addTerms(t, t), t);
        const vec3 color = sh::shadedColor(c.ambient, c.emission, sum);
        for (int o = 0; o < 5; ++o) {
            EXPECT_TRUE(finite4(out[5 * i + o])) << "case " << i << ", output " << o;
            for (int ch = 0; ch < 3; ++ch) EXPECT_LE(out[5 * i + o][ch], limit) << "case " << i << ", output " << o;
        }
        // N = L = E (or L in the tangent plane with shininess 0): every product is exact
        // or the limit, and H = normalize(L + E) is an axis vector, so the bits agree.
        const vec3 expected[5] = {t.diffuse, t.specular, sum.diffuse, sum.specular, color};
        for (int o = 0; o < 5; ++o) {
            for (int ch = 0; ch < 3; ++ch) {
                EXPECT_TRUE(sameBits(out[5 * i + o][ch], expected[o][ch]))
                    << "case " << i << ", output " << o << ", channel " << ch << ": " << out[5 * i + o][ch]
                    << " vs " << expected[o][ch];
            }
        }
    }
    EXPECT_EQ(vec3(out[0]), vec3(limit, 0.0f, limit));   // color * kd overflowed
    EXPECT_EQ(vec3(out[5]), vec3(0.0f));                // ... times N.L = 0: 0, not NaN
    EXPECT_EQ(vec3(out[4]), vec3(limit));               // emission + ambient overflowed

    // Scalars: the power of a cosine above 1, and the attenuation's denominator at 0.
    const ProbeKernel scalars = kernel("scalarGuards", 2, 1,
                                       "outputs[0] = vec4(cosinePower(inputs[0].x, inputs[0].y),\n"
                                       "                  specularLobe(inputs[0].x, inputs[0].y),\n"
                                       "                  spotFalloff(vec3(0.0f, 0.0f, -1.0f), vec3(0.0f, 0.0f, inputs[0].x), 0.5f, inputs[0].y),\n"
                                       "                  quadraticAttenuation(inputs[1].xyz, inputs[0].z));");
    struct ScalarCase {
        float cosine, exponent, distance;
        vec3 attenuation;
    };
    const float above = std::nextafter(1.0f, 2.0f);
    const std::vector<ScalarCase> scalarCases = {
        {above, 1e9f, 0.0f, inverseSquare},       {above, big, 1e-20f, inverseSquare},
        {1.0001f, 1e6f, 1e-31f, inverseLinear},   {1.0f, 1e9f, 0.0f, inverseLinear},
        {above, 2.0f, 0.0f, vec3(3e-39f, 0.0f, 0.0f)}, {0.5f, 2.0f, 2.0f, inverseSquare},
    };
    inputs.clear();
    for (const ScalarCase& c : scalarCases)
        inputs.insert(inputs.end(), {vec4(c.cosine, c.exponent, c.distance, 0.0f), v4(c.attenuation)});
    const std::vector<vec4> sc = probe().evaluate(scalars, inputs);
    for (std::size_t i = 0; i < scalarCases.size(); ++i) {
        const ScalarCase& c = scalarCases[i];
        const std::string at = fmt("c = %.9g, e = %g, d = %g", c.cosine, c.exponent, c.distance);
        const float power = c.cosine > 1.0f ? 1.0f : sh::cosinePower(c.cosine, c.exponent);
        EXPECT_EQ(sc[i].x, power) << at;
        EXPECT_EQ(sc[i].y, power) << at;
        EXPECT_EQ(sc[i].z, power) << at;
        EXPECT_TRUE(sameBits(sc[i].w, sh::quadraticAttenuation(c.attenuation, c.distance))) << at;
        EXPECT_LE(sc[i].w, limit) << at;
    }
}

// The spot cutoff is inclusive, in GLSL as in C++: with D = (0, 0, -1), -L.D is
// exactly L.z (the other products are exact zeros), so a cutoff of exactly L.z puts
// the point on the cone's edge, inside; the next float up puts it outside.
TEST(RasterProbe, SpotCutoffIsInclusive) {
    const ProbeKernel k = kernel("spotFalloff", 2, 1,
                                 "outputs[0] = vec4(spotFalloff(inputs[0].xyz, inputs[1].xyz, inputs[0].w, inputs[1].w));");
    Draw draw(41);
    std::vector<vec4> inputs;
    std::vector<float> expected;
    for (int i = 0; i < 2000; ++i) {
        vec3 toLight = draw.direction();
        toLight.z = std::abs(toLight.z);
        const float exponent = (i % 3 == 0) ? 0.0f : draw.logUniform(1.0, 1000.0);
        const bool onEdge = i % 2 == 0;
        const float cutoff = onEdge ? toLight.z : std::nextafter(toLight.z, 2.0f);
        inputs.insert(inputs.end(), {vec4(0.0f, 0.0f, -1.0f, cutoff), vec4(toLight, exponent)});
        expected.push_back(sh::spotFalloff(vec3(0.0f, 0.0f, -1.0f), toLight, cutoff, exponent));
        // C++ itself: on the edge the factor is c^e (which may underflow), outside 0.
        ASSERT_TRUE(sameBits(expected.back(), onEdge ? sh::cosinePower(toLight.z, exponent) : 0.0f)) << i;
    }
    const std::vector<vec4> gl = probe().evaluate(k, inputs);
    int onEdgeLit = 0;
    for (std::size_t i = 0; i < expected.size(); ++i) {
        const float exponent = inputs[2 * i + 1].w;
        if (i % 2 == 1 || exponent == 0.0f) {
            EXPECT_TRUE(sameBits(gl[i].x, expected[i])) << i << ": " << gl[i].x << " vs " << expected[i];
        } else if (expected[i] > 1e-30f) {
            EXPECT_GT(gl[i].x, 0.0f) << "on the cutoff is inside: " << i;
            ++onEdgeLit;
        }
    }
    EXPECT_GT(onEdgeLit, 300);
}

// ---------------------------------------------------------------------------------
// Adversarial inputs: systematic grids at the edges of float and of the formula, not
// random draws. Cosines near 0 (normal, denormal, signed zeros, tiny negatives), near 1
// (1 - k ulp) and rounded above 1; exponents up to 1e9; denormal colors, attenuation
// coefficients and distances; vectors far from unit length where the formula normalizes
// them; L and E opposite or nearly so. Each family runs in GLSL, in the C++ compile and
// in the double reference above. The measured table and the reasons for the bounds:
// docs/PRECISION.md, section 7.5.

// Denormals. llvmpipe's arithmetic reads denormal operands as 0 and flushes denormal
// results to 0 (DAZ and FTZ); a value it only copies keeps its bits. The C++ compile
// keeps denormals as this test runs it (IEEE), but the tracer runs it under FTZ/DAZ
// (raytrace/fp_mode.h). So every grid checks that each engine gives the same bits on the
// inputs as on the inputs with each denormal replaced by a zero of its sign; GLSL is then
// measured against the reference on those flushed inputs, C++ on the inputs as given.
float flushed(float x) { return std::abs(x) < FLT_MIN ? std::copysign(0.0f, x) : x; }
vec3 flushed(vec3 v) { return vec3(flushed(v.x), flushed(v.y), flushed(v.z)); }
vec4 flushed(vec4 v) { return vec4(flushed(v.x), flushed(v.y), flushed(v.z), flushed(v.w)); }

// A kernel's C++ twin: one record's input vec4s in, its output vec4s out, computed with
// the same formula functions in the same order.
using CxxKernel = void (*)(const vec4* inputs, vec4* outputs);

std::vector<vec4> evaluateInCxx(const ProbeKernel& k, const std::vector<vec4>& inputs, CxxKernel cxx) {
    const std::size_t in = static_cast<std::size_t>(k.inputVec4s), out = static_cast<std::size_t>(k.outputVec4s);
    std::vector<vec4> outputs(inputs.size() / in * out);
    for (std::size_t r = 0; r < inputs.size() / in; ++r) cxx(&inputs[r * in], &outputs[r * out]);
    return outputs;
}

struct GridResults {
    std::vector<vec4> gl;   // GLSL on llvmpipe
    std::vector<vec4> cxx;  // the C++ compile, denormals kept
};

// Runs a grid in both compilers, and checks that both engines read denormal inputs as 0:
// GLSL, and C++ under the tracer's FTZ/DAZ mode, each with the same bits on the grid and
// on its flushed copy. copiedOutput (or -1) is an output vec4 that copies an input
// without arithmetic, so keeps a denormal in both; its family checks it.
GridResults runGrid(const ProbeKernel& k, const std::vector<vec4>& inputs, CxxKernel cxx, int copiedOutput = -1) {
    std::vector<vec4> flushedInputs;
    for (const vec4& v : inputs) flushedInputs.push_back(flushed(v));
    GridResults results{probe().evaluate(k, inputs), evaluateInCxx(k, inputs, cxx)};
    const std::vector<vec4> glFlushed = probe().evaluate(k, flushedInputs);
    std::vector<vec4> tracer, tracerFlushed;
    {
        const shadecheck::raytrace::ScopedFlushDenormals tracerMode;
        tracer = evaluateInCxx(k, inputs, cxx);
        tracerFlushed = evaluateInCxx(k, flushedInputs, cxx);
    }
    int glDiffering = 0, tracerDiffering = 0;
    std::string first;
    for (std::size_t i = 0; i < results.gl.size(); ++i) {
        const int output = static_cast<int>(i % static_cast<std::size_t>(k.outputVec4s));
        if (output == copiedOutput) continue;
        for (int ch = 0; ch < 4; ++ch) {
            const bool glSame = sameBits(results.gl[i][ch], glFlushed[i][ch]);
            const bool tracerSame = sameBits(tracer[i][ch], tracerFlushed[i][ch]);
            glDiffering += !glSame;
            tracerDiffering += !tracerSame;
            if ((!glSame || !tracerSame) && first.empty()) {
                first = fmt("record %g, output %g.%g: GLSL %a", static_cast<double>(i / static_cast<std::size_t>(k.outputVec4s)),
                            output, ch, results.gl[i][ch]) +
                        fmt(" / %a, C++ (FTZ/DAZ) %a / %a", glFlushed[i][ch], tracer[i][ch], tracerFlushed[i][ch]);
            }
        }
    }
    EXPECT_EQ(glDiffering, 0) << k.name << ": GLSL reads a denormal input as non-zero, first " << first;
    EXPECT_EQ(tracerDiffering, 0) << k.name << ": C++ under FTZ/DAZ reads a denormal as non-zero, first " << first;
    return results;
}

// Powers, and the terms they scale, are compared by the log2 of their ratio to the exact
// value, in units of ε. llvmpipe's pow(x, y) = exp2(y log2 x) gets log2 x near 1 only to
// about ε absolutely (exponent plus a polynomial of the mantissa, which cancel for x just
// below 1: log2(1 - 2^-24) comes out as -1.49e-7 for -8.6e-8), so t = y log2 x is off by
// about y ε and the result by a factor 2^(y ε): an error in ulps only while y ε is small.
// The bound a + b max(y, |t|), t the exact result's log2, is the ulps bound of
// PowerMatchesReference to first order; beyond y = 1e6 only this form holds (measured on
// the grid: at most 3.6 + 2.45 max(y, |t|); the constants are about twice that).
constexpr double kPowLog2Base = 8.0;
constexpr double kPowLog2PerUnit = 5.0;

double powLog2BoundEps(double exponent, double exactLog2) {
    return kPowLog2Base + kPowLog2PerUnit * std::max(exponent, std::abs(exactLog2));
}

// C++'s std::pow(float, float) is within an ulp of double (0.5 measured): at most 2ε of
// the result, 2ε / ln 2 of its log2. And the one or two products that scale a power in a
// term (limit(I ks) * lobe, color * spot) round by ε each: 4ε of log2 with room.
constexpr double kCxxPowUlps = 1.0;
constexpr double kCxxPowLog2Eps = 2.0 * kCxxPowUlps / std::numbers::ln2;
constexpr double kProductLog2Eps = 4.0;

// How far value is from exp2(exactLog2), in ε of log2. A value the bound lets fall below
// the normal floats is only required to be at most FLT_MIN: llvmpipe flushes it to 0,
// C++ keeps a denormal with fewer bits; both are within FLT_MIN of exact (not measured).
struct Log2Error {
    bool within = true;
    double eps = 0.0;
    bool measured = false;
};
Log2Error log2Error(float value, double exactLog2, double boundEps) {
    if (!(value >= 0.0f) || !std::isfinite(value)) return {false, HUGE_VAL, true};
    if (exactLog2 - boundEps * kEps < -126.0 && value <= FLT_MIN) return {};
    const double eps = value > 0.0f ? std::abs(std::log2(static_cast<double>(value)) - exactLog2) / kEps : HUGE_VAL;
    return {eps <= boundEps, eps, true};
}

// A rounded dot product of float vectors, one of them normalized by the formula, is
// within kCosineEps ε sum |a_i b_i| of exact (the usual bound of a sum of products, plus
// normalize's relative rounding of each component): absolute for generic unit vectors,
// relative where one of them lies on an axis (N = (0, 0, 1) below).
double cosineRounding(dvec3 a, dvec3 b) {
    return kCosineEps * kEps * (std::abs(a.x * b.x) + std::abs(a.y * b.y) + std::abs(a.z * b.z));
}

// What an absolute error δ of the cosine c does to log2 c^e: e δ / (c ln 2), in ε.
double conditioningLog2Eps(double e, double c, double delta) { return e * delta / (c * std::numbers::ln2) / kEps; }

// A vector's largest component error in ε of scale; a component the reference puts
// below the normal floats must only be within FLT_MIN of it (infinite error otherwise).
double flushAwareError(vec3 result, dvec3 exact, double scale) {
    double worst = 0.0;
    for (int i = 0; i < 3; ++i) {
        const double d = std::abs(static_cast<double>(result[i]) - exact[i]);
        if (std::abs(exact[i]) < FLT_MIN) {
            if (d > FLT_MIN) return HUGE_VAL;
            continue;
        }
        worst = std::max(worst, d / (scale * kEps));
    }
    return worst;
}
double largestComponent(dvec3 v) { return std::max({std::abs(v.x), std::abs(v.y), std::abs(v.z)}); }

// The cosines of the grids.
enum class CosineKind { nearZero, denormal, nearOne, aboveOne };
constexpr const char* kCosineKindNames[] = {"c near 0", "c denormal", "c near 1", "c above 1"};
struct EdgeCosine {
    float value;
    CosineKind kind;
};
std::vector<EdgeCosine> edgeCosines() {
    std::vector<EdgeCosine> cosines;
    for (float c : {1e-7f, 1e-20f, 1e-30f, FLT_MIN, 0.0f, -0.0f, -FLT_MIN, -1e-20f, -1e-7f})
        cosines.push_back({c, CosineKind::nearZero});
    for (float c : {1e-40f, 0x1p-149f, -0x1p-149f, -1e-40f}) cosines.push_back({c, CosineKind::denormal});
    // 1 - k ulp: below 1 the floats are 2^-24 apart, so these are exact.
    for (int k = 0; k <= 64; ++k) cosines.push_back({1.0f - static_cast<float>(k) * 0x1p-24f, CosineKind::nearOne});
    // What N.H of vectors a few ulp longer than 1 rounds to (above 1 the floats are
    // 2^-23 apart), and far beyond.
    for (int k = 1; k <= 4; ++k) cosines.push_back({1.0f + static_cast<float>(k) * 0x1p-23f, CosineKind::aboveOne});
    for (float c : {1.0001f, 2.0f, FLT_MAX}) cosines.push_back({c, CosineKind::aboveOne});
    return cosines;
}

// Exponents: 0 and a denormal (x^0 = 1, and llvmpipe reads 1e-40 as 0), small and
// ordinary ones, and every decade from 1e3 to 1e9 ("huge": shininess or a spot exponent
// as a user may write it).
constexpr float kEdgeExponents[] = {0.0f, 1e-40f, 1e-7f, 0.5f, 1.0f, 10.0f, 100.0f,
                                    1e3f, 1e4f, 1e5f, 1e6f, 1e7f, 1e8f, 1e9f};
bool isHuge(float exponent) { return exponent >= 1e3f; }
constexpr const char* kExponentClassNames[] = {"e < 1e3", "e in [1e3, 1e9]"};

// max(c, 0)^e where the formula takes a convention instead of calling pow (sections 2
// and 7.1): e = 0 gives 1, c <= 0 gives +0, c >= 1 gives 1 (1^e = 1 in both compilers).
std::optional<float> powerConvention(float c, float e) {
    if (e == 0.0f) return 1.0f;
    if (c <= 0.0f) return 0.0f;
    if (c >= 1.0f) return 1.0f;
    return std::nullopt;
}

// The worst GLSL and C++ errors of one input class.
struct ClassWorst {
    Worst gl, cxx;
    int records = 0;
};
void reportClass(const std::string& what, const ClassWorst& worst, const char* unit) {
    if (worst.records == 0) return;
    report(what + " GLSL vs double", worst.gl, unit);
    report(what + " C++ vs double", worst.cxx, unit);
}

TEST(RasterProbe, AdversarialPowerStaysWithinItsBounds) {
    std::vector<vec4> inputs;
    std::vector<CosineKind> kinds;
    for (const EdgeCosine& c : edgeCosines()) {
        for (const float e : kEdgeExponents) {
            inputs.push_back(vec4(c.value, e, 0.0f, 0.0f));
            kinds.push_back(c.kind);
        }
    }
    const GridResults out = runGrid(powerKernel(), inputs, [](const vec4* in, vec4* o) {
        o[0] = vec4(sh::cosinePower(in[0].x, in[0].y), sh::specularLobe(in[0].x, in[0].y), 0.0f, 0.0f);
    });
    ClassWorst log2Errors[4][2], ulps[4][2];
    Worst share, linearShare, linearShareBeyond, flushEffect;
    for (std::size_t i = 0; i < inputs.size(); ++i) {
        const float c = inputs[i].x, e = inputs[i].y, gl = out.gl[i].x, cxx = out.cxx[i].x;
        const int kind = static_cast<int>(kinds[i]), huge = isHuge(e);
        const std::string at = fmt("c = %.9g, e = %g", c, e);
        for (const float v : {gl, out.gl[i].y, cxx}) {
            EXPECT_TRUE(v >= 0.0f && v <= 1.0f && !std::signbit(v)) << "outside [+0, 1] at " << at << ": " << v;
        }
        EXPECT_TRUE(sameBits(gl, out.gl[i].y)) << "specularLobe differs from cosinePower at " << at;

        // GLSL on the inputs as its arithmetic reads them (a denormal c or e is 0).
        const float glC = flushed(c), glE = flushed(e);
        if (const std::optional<float> convention = powerConvention(glC, glE)) {
            EXPECT_TRUE(sameBits(gl, *convention)) << "GLSL convention at " << at << ": " << gl;
        } else {
            const double t = glE * std::log2(static_cast<double>(glC));  // log2 of the exact power
            const double bound = powLog2BoundEps(glE, t);
            const Log2Error error = log2Error(gl, t, bound);
            EXPECT_TRUE(error.within) << "GLSL cosinePower at " << at << ": " << gl << ", exact 2^" << t << ", "
                                      << error.eps << " eps of log2, bound " << bound;
            if (error.measured) {
                log2Errors[kind][huge].gl.update(error.eps, at);
                ++log2Errors[kind][huge].records;
                share.update(error.eps / bound, at);
            }
            const double exact = std::exp2(t);
            if (exact >= FLT_MIN) {
                // The ulps bound of PowerMatchesReference holds while the error is a small
                // factor (up to e = 1e6 here); beyond, only the log2 form does.
                const double glUlps = std::abs(gl - exact) / ulpAt(exact);
                ulps[kind][huge].gl.update(glUlps, at);
                ++ulps[kind][huge].records;
                const double linear = glUlps / powBoundUlps(e, exact);
                (e <= 1e6f ? linearShare : linearShareBeyond).update(linear, at);
                if (e <= 1e6f) {
                    EXPECT_LE(linear, 1.0) << "GLSL cosinePower, ulps, at " << at << ": " << gl;
                }
            }
        }
        // C++ on the inputs as given: pow within an ulp of double, denormal results too.
        if (const std::optional<float> convention = powerConvention(c, e)) {
            EXPECT_TRUE(sameBits(cxx, *convention)) << "C++ convention at " << at << ": " << cxx;
        } else {
            const double exact = ref::power(c, e);
            const double cxxUlps = std::abs(cxx - exact) / ulpAt(exact);
            ulps[kind][huge].cxx.update(cxxUlps, at);
            ++ulps[kind][huge].records;
            if (exact >= FLT_MIN) {
                log2Errors[kind][huge].cxx.update(std::abs(std::log2(cxx / exact)) / kEps, at);
                ++log2Errors[kind][huge].records;
            }
            EXPECT_LE(cxxUlps, kCxxPowUlps) << "C++ cosinePower at " << at << ": " << cxx << " vs " << exact;
        }
        if (c != flushed(c) || e != flushed(e)) {
            flushEffect.update(std::abs(ref::power(c, e) - ref::power(flushed(c), flushed(e))), at);
        }
    }
    for (int kind = 0; kind < 4; ++kind) {
        for (int huge = 0; huge < 2; ++huge) {
            const std::string what = std::string("cosinePower, ") + kCosineKindNames[kind] + ", " + kExponentClassNames[huge] + ",";
            reportClass(what + " log2", log2Errors[kind][huge], "eps");
            reportClass(what, ulps[kind][huge], "ulp");
        }
    }
    report("cosinePower share of the GLSL log2 bound used", share, "");
    report("cosinePower share of the ulps bound used, e <= 1e6", linearShare, "");
    report("cosinePower share of the ulps bound used, e > 1e6", linearShareBeyond, "");
    report("cosinePower: what flushing a denormal input changes", flushEffect, "absolute");
}

// pointLight, attenuatedPointLight, quadraticAttenuation and lightDistance: light offsets
// from 0 to 1e38 through both guards (nothing below 1e-18, the scaled path beyond 1e18),
// in directions on and off the axes (one with a denormal component), denormal colors and
// attenuation coefficients, distances whose squares are denormal or overflow.
// lightDistance, relative error / ε: the roundings of the scaled path (offset * 1e-20,
// the dot product, sqrt, * 1e20) add up to about 2.25ε; 0.96ε measured.
constexpr double kDistanceEps = 3.0;

TEST(RasterProbe, AdversarialLightSamplesStayWithinTheirBounds) {
    const vec3 surfaces[] = {vec3(0.0f), vec3(0.25f, -0.5f, -3.0f)};
    const vec3 directions[] = {vec3(0.0f, 0.0f, 1.0f), vec3(0.6f, 0.0f, 0.8f), vec3(0.57735026f),
                               vec3(-0.26726124f, 0.53452248f, 0.80178373f), vec3(1e-39f, 0.0f, 1.0f)};
    const float lengths[] = {0.0f, 1e-40f, 1e-30f, 5e-19f, 2e-18f, 1e-17f, 1e-10f, 1e-3f,
                             1.0f, 1e3f, 3e9f,   5e17f,  2e18f,  1e30f,  1e38f};
    const vec3 colors[] = {vec3(1.0f, 0.5f, 2.0f), vec3(1e-40f, FLT_MIN, 0.5f), vec3(FLT_MAX, 1.0f, 0.0f)};
    // Plain, inverse-square, inverse-linear, a mix; then denormal coefficients: alone (the
    // denominator is below the guard's 1e-30 in both), or c2 or c1 alone, which llvmpipe
    // reads as 0 where C++ keeps them.
    const vec3 attenuations[] = {vec3(1.0f, 0.0f, 0.0f),    vec3(0.0f, 0.0f, 1.0f),  vec3(0.0f, 1.0f, 0.0f),
                                 vec3(0.5f, 0.25f, 0.125f), vec3(1e-40f, 0.0f, 0.0f), vec3(0.0f, 0.0f, 1e-40f),
                                 vec3(1.0f, 1e-40f, 1e-40f), vec3(0.0f, 1e-40f, 0.0f)};
    // quadraticAttenuation's own distances: denormal, with denormal squares (3e-20,
    // 1e-20) or just normal ones (1e-19 squared is 1e-38, below FLT_MIN too), squares
    // overflowing float (2e19).
    const float distances[] = {0.0f, 1e-40f, 1e-20f, 3e-20f, 1e-19f, 2e-15f, 1.0f, 3e5f, 1e19f, 2e19f};
    std::vector<vec4> inputs;
    for (const vec3 surface : surfaces)
        for (const vec3 direction : directions)
            for (const float length : lengths)
                for (const vec3 color : colors)
                    for (const vec3 k : attenuations)
                        inputs.insert(inputs.end(), {v4(surface + length * direction, 1.0f), v4(color), v4(surface), v4(k)});
    for (const float d : distances)
        for (const vec3 color : colors)
            for (const vec3 k : attenuations)
                inputs.insert(inputs.end(), {v4(vec3(0.0f, 0.0f, 1.0f), d), v4(color), v4(vec3(0.0f)), v4(k)});
    const GridResults out = runGrid(
        lightSampleKernel(), inputs,
        [](const vec4* in, vec4* o) {
            const sh::LightSample p = sh::pointLight(in[0], in[1], in[2]);
            const sh::LightSample a = sh::attenuatedPointLight(in[0], in[1], in[3], in[2]);
            o[0] = vec4(p.toLight, sh::quadraticAttenuation(in[3], in[0].w));
            o[1] = vec4(p.intensity, sh::lightDistance(in[0], in[2]));
            o[2] = vec4(a.toLight, 0.0f);
            o[3] = vec4(a.intensity, 0.0f);
        },
        1);  // pointLight's intensity is the color, copied

    // Classes by the light's distance.
    constexpr const char* kClassNames[] = {"at the point (< 1e-18)", "1e-18 to 1e-3", "1e-3 to 1e18", "beyond 1e18"};
    ClassWorst direction[4], distance[4], intensity[4], attenuation;
    Worst flushEffect;
    int atThePoint = 0, underflowingAttenuation = 0;
    auto denominator = [](dvec3 k, double d) { return k.x + k.y * d + k.z * d * d; };
    auto nearGuard = [](double denominator) { return denominator >= 0.5e-30 && denominator <= 2e-30; };
    for (std::size_t r = 0; r < inputs.size() / 4; ++r) {
        const vec4* in = &inputs[4 * r];
        const vec3 color = in[1];
        const float d = in[0].w;
        const std::string at = fmt("light - surface = (%g, %g, %g)", in[0].x - in[2].x, in[0].y - in[2].y, in[0].z - in[2].z) +
                               fmt(", color.x %g, k = (%g, %g, %g)", color.x, in[3].x, in[3].y, in[3].z) + fmt(", d = %g", d);
        // Each compiler against the reference on the inputs as its arithmetic reads them.
        for (const bool isGl : {true, false}) {
            const vec4* o = &(isGl ? out.gl : out.cxx)[4 * r];
            const char* compiler = isGl ? "GLSL" : "C++";
            const dvec3 light = wide(isGl ? flushed(in[0]) : in[0]), surface = wide(isGl ? flushed(in[2]) : in[2]);
            const dvec3 k = wide(isGl ? flushed(in[3]) : in[3]), c = wide(isGl ? flushed(color) : color);
            const double glOrCxxD = isGl ? flushed(d) : d;
            for (int v = 0; v < 4; ++v) EXPECT_TRUE(finite4(o[v])) << compiler << " output " << v << " at " << at;
            for (int ch = 0; ch < 3; ++ch) EXPECT_LE(o[3][ch], sh::largestRadiance) << compiler << " at " << at;

            // quadraticAttenuation: the guard's value exactly, or a few roundings.
            const double qDenominator = denominator(k, glOrCxxD);
            if (!nearGuard(qDenominator)) {
                const double exact = ref::attenuation(k, glOrCxxD);
                if (qDenominator < 1e-30) {
                    EXPECT_TRUE(sameBits(o[0].w, sh::largestRadiance)) << compiler << " attenuation at the guard, " << at;
                } else if (exact < FLT_MIN) {
                    EXPECT_LE(o[0].w, FLT_MIN) << compiler << " attenuation below the normal floats, " << at;
                } else {
                    const double error = std::abs(o[0].w - exact) / (exact * kEps);
                    (isGl ? attenuation.gl : attenuation.cxx).update(error, at);
                    ++attenuation.records;
                    EXPECT_LE(error, kAttenuationEps) << compiler << " quadraticAttenuation at " << at << ": " << o[0].w;
                }
            }

            const dvec3 offset = light - surface;
            const double squared = glm::dot(offset, offset), length = std::sqrt(squared);
            const int cls = squared < 0.5e-36 ? 0 : length <= 1e-3 ? 1 : length <= 1e18 ? 2 : 3;
            ASSERT_FALSE(squared >= 0.5e-36 && squared <= 2e-36) << "a light at the guard's edge: " << at;
            if (cls == 0) {
                // At the surface point: L = 0 and no light, in both functions, bit for bit.
                for (int v = 0; v < 4; ++v) {
                    EXPECT_TRUE(sameBits(o[v].x, 0.0f) && sameBits(o[v].y, 0.0f) && sameBits(o[v].z, 0.0f))
                        << compiler << " output " << v << " at the point, " << at;
                }
                atThePoint += isGl;
                continue;
            }
            // The color passes through pointLight unchanged, denormals included: a copy.
            EXPECT_TRUE(sameBits(o[1].x, color.x) && sameBits(o[1].y, color.y) && sameBits(o[1].z, color.z))
                << compiler << " pointLight intensity at " << at;
            EXPECT_TRUE(sameBits(o[0].x, o[2].x) && sameBits(o[0].y, o[2].y) && sameBits(o[0].z, o[2].z)) << at;
            const double directionError = vectorError(o[0], ref::unit(offset));
            const double distanceError = std::abs(o[1].w - length) / (length * kEps);
            (isGl ? direction[cls].gl : direction[cls].cxx).update(directionError, at);
            (isGl ? distance[cls].gl : distance[cls].cxx).update(distanceError, at);
            ++direction[cls].records;
            ++distance[cls].records;
            EXPECT_LE(directionError, kDirectionEps) << compiler << " toLight at " << at;
            EXPECT_LE(distanceError, kDistanceEps) << compiler << " lightDistance at " << at << ": " << o[1].w;
            const ref::Sample a = ref::attenuatedPoint(light, c, k, surface);
            if (ref::attenuation(k, length) < FLT_MIN) {
                // An attenuation below the normal floats (1e-38 at 1e38 with c1 = 1) is
                // flushed by llvmpipe, kept with fewer bits by C++, and below 2^-149 (1e-76
                // at 1e38 with c2 = 1, where c2 d^2 overflows float) 0 in both: the
                // intensity is then within color * FLT_MIN of exact, not relatively.
                for (int ch = 0; ch < 3; ++ch) {
                    EXPECT_LE(std::abs(o[3][ch] - a.intensity[ch]), c[ch] * FLT_MIN) << compiler << " intensity at " << at;
                }
                ++underflowingAttenuation;
            } else if (!nearGuard(denominator(k, length))) {
                const double error = flushAwareError(o[3], a.intensity, largestComponent(a.intensity));
                (isGl ? intensity[cls].gl : intensity[cls].cxx).update(error, at);
                ++intensity[cls].records;
                EXPECT_LE(error, kAttenuationEps) << compiler << " attenuatedPointLight intensity at " << at << ": ("
                                                  << o[3].x << ", " << o[3].y << ", " << o[3].z << ")";
            }
        }
        // What llvmpipe's flush changes in the attenuation: a factor.
        const double raw = ref::attenuation(wide(in[3]), d), flush = ref::attenuation(wide(flushed(in[3])), flushed(d));
        if (raw > 0.0 && flush > 0.0) flushEffect.update(std::max(raw / flush, flush / raw), at);
    }
    for (int cls = 1; cls < 4; ++cls) {
        const std::string name = std::string(", light ") + kClassNames[cls];
        reportClass("pointLight toLight" + name, direction[cls], "eps");
        reportClass("lightDistance" + name, distance[cls], "eps rel");
        reportClass("attenuatedPointLight intensity" + name, intensity[cls], "eps rel");
    }
    reportClass("quadraticAttenuation", attenuation, "eps rel");
    std::printf("[ measured ] lights at the surface point (all outputs +0): %d of %zu; attenuation below FLT_MIN: %d\n",
                atThePoint, inputs.size() / 4, underflowingAttenuation / 2);
    report("quadraticAttenuation: what flushing a denormal input changes", flushEffect, "factor");
}

// spotFalloff and spotLight. On the axis (D = (0, 0, -1), L = (-s, -0, c)) -L.D is
// exactly c, so the grid's cosines reach the spot as they are, against cutoffs of 90
// degrees, 60 degrees, 0.0020 rad and 0; off the axis, L is D turned by angles from 0 to
// 92 degrees, so -L.D is a rounded dot product. spotLight puts the light at 1e-10, 1 and
// 1e30 along L (its L is then normalize's), with a plain and a denormal color.
TEST(RasterProbe, AdversarialSpotStaysWithinItsBounds) {
    const ProbeKernel k = kernel("edgeSpot", 5, 2,
                                 "outputs[0] = vec4(spotFalloff(inputs[0].xyz, inputs[1].xyz, inputs[0].w, inputs[1].w),\n"
                                 "                  cosinePower(inputs[2].w, inputs[1].w), 0.0f, 0.0f);\n"
                                 "LightSample s = spotLight(inputs[2].xyz, inputs[0].xyz, inputs[0].w, inputs[1].w,\n"
                                 "                          inputs[3].xyz, inputs[4].xyz, vec3(0.0f));\n"
                                 "outputs[1] = vec4(s.intensity, 0.0f);");
    const vec3 attenuation(1.0f, 0.0f, 0.0f);  // exactly 1: the spot factor alone
    const float lightDistances[] = {1e-10f, 1.0f, 1e30f};
    const vec3 colors[] = {vec3(1.0f, 0.5f, 2.0f), vec3(1e-40f, FLT_MIN, 1.0f)};
    std::vector<vec4> inputs;
    std::vector<bool> onAxis;
    auto add = [&](vec3 direction, float cosCutoff, vec3 toLight, float exponent, float cosine, bool axis) {
        for (const float distance : lightDistances) {
            for (const vec3 color : colors) {
                // The light along L (along the axis for a cosine above 1, whose L is longer than 1).
                const vec3 light = distance * vec3(toLight.x, toLight.y, std::min(toLight.z, 1.0f));
                inputs.insert(inputs.end(), {v4(direction, cosCutoff), v4(toLight, exponent), v4(light, cosine), v4(color),
                                             v4(attenuation)});
                onAxis.push_back(axis);
            }
        }
    };
    const vec3 down(0.0f, 0.0f, -1.0f);
    for (const EdgeCosine& c : edgeCosines()) {
        const float side = std::abs(c.value) <= 1.0f
                               ? static_cast<float>(std::sqrt(1.0 - static_cast<double>(c.value) * c.value))
                               : 0.0f;
        const vec3 toLight(-side, -0.0f, c.value);
        for (const float cutoff : {0.0f, 0.5f, 1.0f - 32.0f * 0x1p-24f, 1.0f})
            for (const float e : kEdgeExponents) add(down, cutoff, toLight, e, c.value, true);
    }
    const dvec3 d = ref::unit(dvec3(0.3, -0.4, -0.866)), across = ref::unit(glm::cross(d, dvec3(1.0, 0.0, 0.0)));
    for (const double angle : {0.0, 1e-7, 1e-5, 1e-3, 0.1, 1.0, 1.5707963267948966, 1.6}) {
        const vec3 toLight = vec3(-(std::cos(angle) * d + std::sin(angle) * across));
        for (const float cutoff : {0.0f, 0.5f})
            for (const float e : kEdgeExponents) add(vec3(d), cutoff, toLight, e, 0.5f, false);
    }
    const GridResults out = runGrid(k, inputs, [](const vec4* in, vec4* o) {
        o[0] = vec4(sh::spotFalloff(in[0], in[1], in[0].w, in[1].w), sh::cosinePower(in[2].w, in[1].w), 0.0f, 0.0f);
        o[1] = vec4(sh::spotLight(in[2], in[0], in[0].w, in[1].w, in[3], in[4], vec3(0.0f)).intensity, 0.0f);
    });

    ClassWorst falloff[2], spot[2];
    Worst flushEffect, share;
    int axisRecords = 0, nearCutoff = 0;
    for (std::size_t r = 0; r < onAxis.size(); ++r) {
        const vec4* in = &inputs[5 * r];
        const std::string at = fmt("D = (%.3g, %.3g, %.3g)", in[0].x, in[0].y, in[0].z) +
                               fmt(", L = (%.9g, %g, %.9g), cutoff %.9g", in[1].x, in[1].y, in[1].z, in[0].w) +
                               fmt(", e = %g, light at %g", in[1].w, glm::length(wide(in[2])));
        for (const bool isGl : {true, false}) {
            const vec4* o = &(isGl ? out.gl : out.cxx)[2 * r];
            const char* compiler = isGl ? "GLSL" : "C++";
            auto view = [&](vec4 v) { return isGl ? flushed(v) : v; };
            const dvec3 direction = wide(view(in[0])), toLight = wide(view(in[1])), light = wide(view(in[2]));
            const dvec3 color = wide(view(in[3]));
            const double cutoff = view(in[0]).w, e = view(in[1]).w;
            const int huge = isHuge(in[1].w);
            auto powerBound = [&](double t) { return isGl ? powLog2BoundEps(e, t) : kCxxPowLog2Eps; };
            EXPECT_TRUE(finite4(o[0]) && finite4(o[1])) << compiler << " at " << at;
            for (const float v : {o[0].x, o[0].y}) {
                EXPECT_TRUE(v >= 0.0f && v <= 1.0f && !std::signbit(v)) << compiler << " falloff at " << at << ": " << v;
            }
            for (int ch = 0; ch < 3; ++ch) {
                EXPECT_TRUE(o[1][ch] >= 0.0f && o[1][ch] <= in[3][ch]) << compiler << " spotLight at " << at;
            }

            // spotFalloff. On the axis: -L.D = c exactly, so the falloff is 0 outside
            // the cone and cosinePower(c, e) inside (cutoff inclusive), bit for bit.
            const double cosine = glm::dot(-toLight, direction);
            if (onAxis[r]) {
                EXPECT_EQ(cosine, static_cast<double>(view(in[2]).w)) << at;
                const float expected = cosine < cutoff ? 0.0f : o[0].y;
                EXPECT_TRUE(sameBits(o[0].x, expected)) << compiler << " falloff on the axis at " << at << ": " << o[0].x
                                                        << " vs " << expected;
                axisRecords += isGl;
            } else if (std::abs(cosine - cutoff) > 1e-5) {
                const double delta = cosineRounding(toLight, direction);
                if (cosine < cutoff) {
                    EXPECT_TRUE(sameBits(o[0].x, 0.0f)) << compiler << " outside the cone at " << at;
                } else if (cosine > 2.0 * delta) {  // else c is its own rounding: any c^e in [0, 1]
                    const double t = e * std::log2(std::min(cosine, 1.0));
                    const double bound = powerBound(t) + conditioningLog2Eps(e, cosine, delta);
                    const Log2Error error = log2Error(o[0].x, t, bound);
                    EXPECT_TRUE(error.within) << compiler << " spotFalloff at " << at << ": " << o[0].x << ", exact 2^" << t;
                    if (error.measured) {
                        (isGl ? falloff[huge].gl : falloff[huge].cxx).update(error.eps, at);
                        ++falloff[huge].records;
                        if (isGl) share.update(error.eps / bound, at);
                    }
                }
            }

            // spotLight: L from normalize, so -L.D is rounded on the axis too.
            const ref::Sample exact = ref::spotLight(light, direction, cutoff, e, color, wide(in[4]), dvec3(0.0));
            const double spotCosine = glm::dot(-exact.toLight, direction);
            if (std::abs(spotCosine - cutoff) <= 1e-5) {
                nearCutoff += isGl;
                continue;  // either side of the cutoff is right
            }
            const double delta = cosineRounding(exact.toLight, direction);
            for (int ch = 0; ch < 3; ++ch) {
                if (spotCosine < cutoff) {
                    EXPECT_TRUE(sameBits(o[1][ch], 0.0f)) << compiler << " spotLight outside the cone at " << at;
                } else if (spotCosine > 2.0 * delta) {
                    const double t = e * std::log2(std::min(spotCosine, 1.0));
                    const double bound = powerBound(t) + conditioningLog2Eps(e, spotCosine, delta) + kProductLog2Eps;
                    const Log2Error error = log2Error(o[1][ch], std::log2(color[ch]) + t, bound);
                    EXPECT_TRUE(error.within) << compiler << " spotLight at " << at << ", channel " << ch << ": " << o[1][ch]
                                              << ", exact " << exact.intensity[ch];
                    if (error.measured) {
                        (isGl ? spot[huge].gl : spot[huge].cxx).update(error.eps, at);
                        ++spot[huge].records;
                        if (isGl) share.update(error.eps / bound, at);
                    }
                }
            }
        }
        const dvec3 l = wide(in[1]), fl = wide(flushed(in[1]));
        if (in[1] != flushed(in[1])) {
            flushEffect.update(std::abs(ref::spot(wide(in[0]), l, in[0].w, in[1].w) -
                                        ref::spot(wide(flushed(in[0])), fl, flushed(in[0].w), flushed(in[1].w))),
                               at);
        }
    }
    for (int huge = 0; huge < 2; ++huge) {
        const std::string name = std::string(", ") + kExponentClassNames[huge];
        reportClass("spotFalloff off the axis, log2" + name, falloff[huge], "eps");
        reportClass("spotLight intensity, log2" + name, spot[huge], "eps");
    }
    report("spotFalloff and spotLight share of the GLSL bound used", share, "");
    std::printf("[ measured ] spotFalloff on the axis (= cosinePower, bit for bit): %d records; spotLight within "
                "1e-5 of the cutoff left out: %d of %zu\n",
                axisRecords, nearCutoff, onAxis.size());
    report("spotFalloff: what flushing a denormal input changes", flushEffect, "absolute");
}

// blinnPhong. Cosines of the grid as N.L and N.H at once (N = (0, 0, 1), L = E = (-s,
// -0, c), so N.L is c exactly and N.H is c to normalize's rounding; above 1 through a
// normal longer than 1), with every exponent and with denormal colors; normals of length
// 1e-10 and 1e10 and lights of length 1e-10 and 1e10 (the formula takes N and L as
// given and normalizes only L + E); and E turned from -L by 0 to 0.1 rad, through the
// |L + E|^2 < 1e-12 guard. Here L and E are exact inputs, so L + E is exact (its
// components are sums of nearly opposite floats, Sterbenz) and H is off by normalize's
// rounding only: the 1/|L+E| of BlinnPhongMatchesReference, which stands for L's own
// rounding in pointLight, does not apply.
TEST(RasterProbe, AdversarialBlinnPhongStaysWithinItsBounds) {
    constexpr int kClasses = 9;
    constexpr const char* kClassNames[kClasses] = {
        "N.L, N.H near 0",  "N.L, N.H near 1, s < 1e3",   "N.L, N.H near 1, s >= 1e3",
        "N.H above 1",      "denormal c or s",            "|N|, |L| 1e-10..1e10, s < 1e3",
        "|N|, |L| 1e-10..1e10, s >= 1e3", "L, E (nearly) opposite, s < 1e3", "L, E (nearly) opposite, s >= 1e3"};
    std::vector<ShadingCase> cases;
    auto add = [&](vec3 toLight, vec3 normal, vec3 toEye, bool denormalColors, float shininess, int cls) {
        ShadingCase c;
        c.toLight = toLight;
        c.normal = normal;
        c.toEye = toEye;
        c.shininess = shininess;
        c.intensity = denormalColors ? vec3(0.9f, 1e-40f, FLT_MIN) : vec3(0.9f, 0.7f, 1.3f);
        c.kd = denormalColors ? vec3(1e-40f, 0.6f, 0.6f) : vec3(0.6f, 0.35f, 0.8f);
        c.ks = denormalColors ? vec3(0.45f, 0.75f, 1e-40f) : vec3(0.45f, 0.75f, 0.3f);
        c.band = flushed(shininess) != shininess ? 4 : cls;  // denormal colors stay in their class
        cases.push_back(c);
    };
    const vec3 up(0.0f, 0.0f, 1.0f);
    for (const EdgeCosine& c : edgeCosines()) {
        for (const bool denormalColors : {false, true}) {
            for (const float s : kEdgeExponents) {
                if (c.kind == CosineKind::aboveOne) {
                    // N longer than 1 (up to 2: the formula takes N as given, so a normal of
                    // length λ scales the diffuse term by λ, and FLT_MAX would overflow it).
                    if (c.value <= 2.0f) add(up, vec3(0.0f, 0.0f, c.value), up, denormalColors, s, 3);
                    continue;
                }
                const float side = static_cast<float>(std::sqrt(1.0 - static_cast<double>(c.value) * c.value));
                const vec3 l(-side, -0.0f, c.value);
                const int cls = c.kind == CosineKind::denormal ? 4 : c.kind == CosineKind::nearZero ? 0 : isHuge(s) ? 2 : 1;
                add(l, up, l, denormalColors, s, cls);
            }
        }
    }
    // Unnormalized: n, t orthonormal; L and E symmetric about n, N at n or 0.02 rad off it.
    const dvec3 n(0.36, 0.48, 0.8), t(0.8, -0.6, 0.0);
    const vec3 towardsLight = vec3(ref::unit(n + 0.3 * t)), towardsEye = vec3(ref::unit(n - 0.3 * t));
    for (const vec3 normal : {vec3(n), vec3(ref::unit(n + 0.02 * t))})
        for (const float normalLength : {1e-10f, 1.0f, 1e10f})
            for (const float lightLength : {1e-10f, 1.0f, 1e10f})
                for (const float s : kEdgeExponents)
                    add(lightLength * towardsLight, normalLength * normal, towardsEye, false, s, isHuge(s) ? 6 : 5);
    // Nearly opposite: E = -(L turned by angle), with N at H, up, and elsewhere.
    const vec3 opposite(0.6f, 0.0f, 0.8f);
    const dvec3 turn(-0.8, 0.0, 0.6);
    for (const double angle : {0.0, 1e-7, 3e-7, 7e-7, 2e-6, 1e-5, 1e-3, 0.1}) {
        const vec3 toEye = vec3(-(std::cos(angle) * wide(opposite) + std::sin(angle) * turn));
        const dvec3 sum = wide(opposite) + wide(toEye);
        const vec3 atH = angle == 0.0 ? up : vec3(ref::unit(sum));
        for (const vec3 normal : {atH, up, vec3(0.36f, 0.48f, 0.8f)})
            for (const float s : kEdgeExponents) add(opposite, normal, toEye, false, s, isHuge(s) ? 8 : 7);
    }
    const GridResults out = runGrid(kernel("blinnPhong", 6, 2, kBlinnPhongKernel), shadingInputs(cases),
                                    [](const vec4* in, vec4* o) {
                                        sh::LightSample light;
                                        light.toLight = in[0];
                                        light.intensity = in[1];
                                        const sh::LightTerms terms = sh::blinnPhong(light, in[2], in[3], in[4], in[5], in[0].w);
                                        o[0] = vec4(terms.diffuse, 0.0f);
                                        o[1] = vec4(terms.specular, 0.0f);
                                    });

    ClassWorst diffuse[kClasses], specular[kClasses];
    Worst share, flushEffect;
    int guarded = 0, zeroSignsDiffer = 0;
    for (std::size_t i = 0; i < cases.size(); ++i) {
        const ShadingCase& raw = cases[i];
        const std::string at = fmt("L = (%.9g, %g, %.9g)", raw.toLight.x, raw.toLight.y, raw.toLight.z) +
                               fmt(", N = (%g, %g, %.9g)", raw.normal.x, raw.normal.y, raw.normal.z) +
                               fmt(", E = (%.9g, %g, %.9g)", raw.toEye.x, raw.toEye.y, raw.toEye.z) +
                               fmt(", s = %g", raw.shininess);
        for (const bool isGl : {true, false}) {
            const vec4* o = &(isGl ? out.gl : out.cxx)[2 * i];
            const char* compiler = isGl ? "GLSL" : "C++";
            auto view = [&](vec3 v) { return isGl ? flushed(v) : v; };
            const dvec3 l = wide(view(raw.toLight)), n = wide(view(raw.normal)), eye = wide(view(raw.toEye));
            const vec3 intensity = view(raw.intensity), kd = view(raw.kd), ks = view(raw.ks);
            const float s = isGl ? flushed(raw.shininess) : raw.shininess;
            const ref::Terms exact = ref::blinnPhong({l, wide(intensity)}, n, eye, wide(kd), wide(ks), s);
            EXPECT_TRUE(finite4(o[0]) && finite4(o[1])) << compiler << " at " << at;
            const dvec3 sum = l + eye;
            const bool guard = exact.halfSquared < 1e-12;
            ASSERT_FALSE(exact.halfSquared >= 0.5e-12 && exact.halfSquared <= 2e-12) << "at the guard's edge: " << at;
            const dvec3 h = guard ? dvec3(0.0) : sum / std::sqrt(exact.halfSquared);
            const double nDotH = glm::dot(n, h), delta = cosineRounding(n, h);
            guarded += guard && isGl;
            for (int ch = 0; ch < 3; ++ch) {
                // Diffuse: a dot product and two products, in ε of A = I kd |N| |L|. I kd
                // below the normal floats is flushed (GLSL) or denormal (C++): off by up to
                // FLT_MIN before N.L (up to |N| |L|) multiplies it.
                const double lengths = glm::length(n) * glm::length(l);
                const double a = static_cast<double>(intensity[ch]) * kd[ch] * lengths;
                const double diffuseDifference = std::abs(o[0][ch] - exact.diffuse[ch]);
                const double diffuseError = std::abs(exact.diffuse[ch]) < FLT_MIN
                                                ? (std::abs(o[0][ch]) <= FLT_MIN ? 0.0 : HUGE_VAL)
                                                : std::max(0.0, diffuseDifference - FLT_MIN * lengths) / (a * kEps);
                (isGl ? diffuse[raw.band].gl : diffuse[raw.band].cxx).update(diffuseError, at);
                ++diffuse[raw.band].records;
                EXPECT_LE(diffuseError, kDiffuseEps) << compiler << " diffuse at " << at << ", channel " << ch << ": " << o[0][ch];
                // max(N.L, 0) for N.L <= 0: +0 in GLSL; in C++ -0 where N.L is -0 (GLM's
                // max(x, y) is x unless x < y). Equal as values, and the sums that follow
                // (0 + -0 = +0) erase the sign.
                if (exact.diffuse[ch] == 0.0 && glm::dot(n, l) <= 0.0) {
                    EXPECT_EQ(o[0][ch], 0.0f) << compiler << " diffuse, N.L <= 0, at " << at;
                    if (isGl) {
                        EXPECT_TRUE(sameBits(o[0][ch], 0.0f)) << "GLSL diffuse, N.L <= 0, at " << at;
                    } else {
                        zeroSignsDiffer += std::signbit(o[0][ch]);
                    }
                }

                // Specular: +0 at the guard; I ks exactly at s = 0 (the lobe is 1); never
                // -0 and never above I ks (the lobe is at most 1); else the power's bound
                // in log2, plus the conditioning of N.H's rounding, plus two products.
                const float product = isGl ? flushed(intensity[ch] * ks[ch]) : intensity[ch] * ks[ch];
                const float value = o[1][ch];
                EXPECT_TRUE(!std::signbit(value) && value <= product) << compiler << " specular at " << at << ": " << value;
                if (guard) {
                    EXPECT_TRUE(sameBits(value, 0.0f)) << compiler << " specular at the L = -E guard, " << at;
                } else if (s == 0.0f || raw.band == 3) {
                    // The lobe is exactly 1: s = 0, or N.H above 1 (H = (0, 0, 1) exactly).
                    EXPECT_TRUE(sameBits(value, product)) << compiler << " specular, lobe 1, at " << at << ": " << value;
                } else if (nDotH < -2.0 * delta) {
                    EXPECT_TRUE(sameBits(value, 0.0f)) << compiler << " specular, N.H < 0, " << at;
                } else if (nDotH > 2.0 * delta) {  // else N.H is its own rounding: any lobe in [0, 1]
                    const double t = s * std::log2(std::min(nDotH, 1.0));
                    const double bound = (isGl ? powLog2BoundEps(s, t) : kCxxPowLog2Eps) +
                                         conditioningLog2Eps(s, nDotH, delta) + kProductLog2Eps;
                    const double exactLog2 = std::log2(static_cast<double>(intensity[ch]) * ks[ch]) + t;
                    const Log2Error error = log2Error(value, exactLog2, bound);
                    EXPECT_TRUE(error.within) << compiler << " specular at " << at << ", channel " << ch << ": " << value
                                              << ", exact " << exact.specular[ch] << ", " << error.eps << " eps of log2, bound "
                                              << bound;
                    if (error.measured) {
                        (isGl ? specular[raw.band].gl : specular[raw.band].cxx).update(error.eps, at);
                        ++specular[raw.band].records;
                        if (isGl) share.update(error.eps / bound, at);
                    }
                }
            }
        }
        {  // what flushing changes (0 where no input is denormal)
            const ref::Terms a = ref::blinnPhong({wide(raw.toLight), wide(raw.intensity)}, wide(raw.normal), wide(raw.toEye),
                                                 wide(raw.kd), wide(raw.ks), raw.shininess);
            const ref::Terms b = ref::blinnPhong({wide(flushed(raw.toLight)), wide(flushed(raw.intensity))}, wide(flushed(raw.normal)),
                                                 wide(flushed(raw.toEye)), wide(flushed(raw.kd)), wide(flushed(raw.ks)),
                                                 flushed(raw.shininess));
            flushEffect.update(largestComponent(glm::abs(a.specular - b.specular) + glm::abs(a.diffuse - b.diffuse)), at);
        }
    }
    for (int cls = 0; cls < kClasses; ++cls) {
        reportClass(std::string("blinnPhong diffuse, ") + kClassNames[cls] + ",", diffuse[cls], "eps of A");
        reportClass(std::string("blinnPhong specular, log2, ") + kClassNames[cls] + ",", specular[cls], "eps");
    }
    report("blinnPhong specular share of the GLSL bound used", share, "");
    std::printf("[ measured ] blinnPhong: %d of %zu records at the L = -E guard; C++ diffuse -0 (GLSL +0) at N.L = -0: %d "
                "values\n",
                guarded, cases.size(), zeroSignsDiffer);
    report("blinnPhong: what flushing a denormal input changes", flushEffect, "absolute");
}

}  // namespace
