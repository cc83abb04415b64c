// The formula probe: the GLSL compile of shading/blinn_phong.glsl, run by llvmpipe on
// arrays of inputs (raster/formula_probe.h), against the C++ compile (shading/shading.h)
// and a double-precision reference written here from the formula. The measured errors
// and the reasons for these bounds are in docs/PRECISION.md, section "GLSL on llvmpipe
// against C++ and double"; the `[ measured ]` lines printed here are its numbers.
#include "raster/formula_probe.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cfloat>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <random>
#include <string>
#include <vector>

#include "raster/program.h"
#include "shading/shading.h"

namespace {

namespace sh = shadecheck::shading;
using glm::dvec3;
using glm::vec3;
using glm::vec4;
using shadecheck::raster::FormulaProbe;
using shadecheck::raster::ProbeKernel;

constexpr double kEps = 0x1p-24;  // float's unit roundoff

// ---------------------------------------------------------------------------------
// The double reference: the formula of shared/SCENE_LANGUAGE.md, with the conventions
// of docs/PRECISION.md section 2, evaluated in double on the float inputs (widened).
namespace ref {

double power(double c, double e) {
    if (e == 0.0) return 1.0;
    return c <= 0.0 ? 0.0 : std::pow(c, e);
}
double attenuation(dvec3 k, double d) { return 1.0 / (k.x + k.y * d + k.z * d * d); }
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
    return {unit(lightPosition - surface), color};
}
Sample attenuatedPoint(dvec3 lightPosition, dvec3 color, dvec3 k, dvec3 surface) {
    Sample s = point(lightPosition, color, surface);
    s.intensity *= attenuation(k, glm::length(lightPosition - surface));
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
    t.diffuse = light.intensity * kd * std::max(glm::dot(n, light.toLight), 0.0);
    const dvec3 sum = light.toLight + toEye;
    t.halfSquared = glm::dot(sum, sum);
    if (t.halfSquared < 1e-12) return t;
    t.specular = light.intensity * ks * power(glm::dot(n, unit(sum)), s);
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

// The spacing of floats at |x| (x a normal float value).
double ulpAt(double x) {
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

bool sameBits(float a, float b) { return std::bit_cast<std::uint32_t>(a) == std::bit_cast<std::uint32_t>(b); }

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

TEST(RasterProbe, PowerMatchesReference) {
    const ProbeKernel k = kernel("cosinePower", 1, 1,
                                 "outputs[0] = vec4(cosinePower(inputs[0].x, inputs[0].y),\n"
                                 "                  specularLobe(inputs[0].x, inputs[0].y), 0.0f, 0.0f);");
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
    const ProbeKernel k = kernel("cosinePower", 1, 1,
                                 "outputs[0] = vec4(cosinePower(inputs[0].x, inputs[0].y),\n"
                                 "                  specularLobe(inputs[0].x, inputs[0].y), 0.0f, 0.0f);");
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

TEST(RasterProbe, LightSamplesMatchReference) {
    const ProbeKernel k = kernel("lightSamples", 4, 4,
                                 "LightSample p = pointLight(inputs[0].xyz, inputs[1].xyz, inputs[2].xyz);\n"
                                 "LightSample a = attenuatedPointLight(inputs[0].xyz, inputs[1].xyz, inputs[3].xyz,\n"
                                 "                                     inputs[2].xyz);\n"
                                 "outputs[0] = vec4(p.toLight, quadraticAttenuation(inputs[3].xyz, inputs[0].w));\n"
                                 "outputs[1] = vec4(p.intensity, 0.0f);\n"
                                 "outputs[2] = vec4(a.toLight, 0.0f);\n"
                                 "outputs[3] = vec4(a.intensity, 0.0f);");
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

}  // namespace
