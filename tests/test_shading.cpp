// Tests of shading/shading.h: the C++ float compile of shading/blinn_phong.glsl against
// an independent double-precision reference of the formula, plus its edge cases.
#include "shading/shading.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <limits>
#include <numbers>
#include <ostream>
#include <random>
#include <sstream>
#include <string>
#include <utility>

// Failure messages print vectors as numbers (found by argument-dependent lookup).
namespace glm {
void PrintTo(const vec3& v, std::ostream* os) {
    *os << "(" << v.x << ", " << v.y << ", " << v.z << ")";
}
}  // namespace glm

namespace {

namespace sh = shadecheck::shading;
using glm::dvec3;
using glm::vec3;

constexpr double kEps = 0x1p-24;  // float's unit roundoff: half an ulp of 1

// ---------------------------------------------------------------------------------
// The reference: shared/SCENE_LANGUAGE.md's formula written again, in double, from
// the formula rather than from the .glsl. Inputs are the float inputs, widened.
namespace ref {

dvec3 wide(vec3 v) { return dvec3(v); }
dvec3 unit(dvec3 v) { return v / std::sqrt(glm::dot(v, v)); }

// max(c, 0)^e, with x^0 = 1 for every x (the limit), for e >= 0.
double power(double c, double e) {
    if (e == 0.0) return 1.0;
    return c <= 0.0 ? 0.0 : std::pow(c, e);
}

// The spot factor as a function of c = -L.D: a step at the cutoff, then c^e.
double spot(double c, double cosCutoff, double e) {
    return c < cosCutoff ? 0.0 : power(c, e);
}

}  // namespace ref

// ---------------------------------------------------------------------------------
// One shading problem, all inputs in float as the engines hold them.
enum class Kind { Directional, Point, Attenuated, Spot };

struct Problem {
    Kind kind = Kind::Directional;
    vec3 normal{0.0f}, toEye{0.0f};
    vec3 towardsLight{0.0f};  // directional only
    vec3 lightPosition{0.0f}, surfacePosition{0.0f}, attenuation{1.0f, 0.0f, 0.0f};
    vec3 spotDirection{0.0f};
    float cosCutoff = -1.0f, spotExponent = 0.0f;
    vec3 color{1.0f}, diffuse{1.0f}, specular{1.0f};
    float shininess = 1.0f;
};

sh::LightSample floatLight(const Problem& p) {
    switch (p.kind) {
        case Kind::Directional: return sh::directionalLight(p.towardsLight, p.color);
        case Kind::Point: return sh::pointLight(p.lightPosition, p.color, p.surfacePosition);
        case Kind::Attenuated:
            return sh::attenuatedPointLight(p.lightPosition, p.color, p.attenuation,
                                            p.surfacePosition);
        case Kind::Spot:
            return sh::spotLight(p.lightPosition, p.spotDirection, p.cosCutoff,
                                 p.spotExponent, p.color, p.attenuation, p.surfacePosition);
    }
    return {};
}

sh::LightTerms floatTerms(const Problem& p) {
    return sh::blinnPhong(floatLight(p), p.normal, p.toEye, p.diffuse, p.specular,
                          p.shininess);
}

// The reference's answer, with the intermediate cosines the error bound needs.
struct Reference {
    dvec3 toLight{0.0};
    double atten = 1.0, c = 1.0, spot = 1.0;  // c = -L.D
    double nDotL = 0.0, nDotH = 0.0;
    double halfLength = 2.0;  // |L + E|
    bool hasHalfVector = true;
    dvec3 diffuse{0.0}, specular{0.0};
};

Reference reference(const Problem& p) {
    Reference r;
    const dvec3 offset = ref::wide(p.lightPosition) - ref::wide(p.surfacePosition);
    const dvec3 k = ref::wide(p.attenuation);
    const double d = std::sqrt(glm::dot(offset, offset));
    r.toLight = p.kind == Kind::Directional ? ref::wide(p.towardsLight) : ref::unit(offset);
    if (p.kind == Kind::Attenuated || p.kind == Kind::Spot)
        r.atten = 1.0 / (k.x + k.y * d + k.z * d * d);
    if (p.kind == Kind::Spot) {
        r.c = glm::dot(-r.toLight, ref::wide(p.spotDirection));
        r.spot = ref::spot(r.c, p.cosCutoff, p.spotExponent);
    }
    const dvec3 n = ref::wide(p.normal);
    const dvec3 sum = r.toLight + ref::wide(p.toEye);
    r.nDotL = glm::dot(n, r.toLight);
    r.halfLength = std::sqrt(glm::dot(sum, sum));
    r.hasHalfVector = r.halfLength > 0.0;
    r.nDotH = r.hasHalfVector ? glm::dot(n, ref::unit(sum)) : 0.0;
    const dvec3 light = ref::wide(p.color) * r.atten * r.spot;
    r.diffuse = light * ref::wide(p.diffuse) * std::max(r.nDotL, 0.0);
    r.specular = r.hasHalfVector
                     ? light * ref::wide(p.specular) * ref::power(r.nDotH, p.shininess)
                     : dvec3(0.0);
    return r;
}

// ---------------------------------------------------------------------------------
// The error bound. A term is  A * S(c) * P(x):  A = color * atten * k (a product of
// positive factors), S the spot factor of c = -L.D (1 without a spot), and
// P(x) = max(x, 0)^exponent with x = N.L (exponent 1) or N.H (exponent shininess).
// The float code gets each cosine within δ = kCosineError (N.H within δ (1 + 1/|L+E|),
// see halfVectorError), and A and pow's result within a relative aε, a = kProductUlps,
// ε = 2^-24. S and P are non-decreasing, so the float term lies in
//     [A (1 - aε) S(c - δ) P(x - δ),  A (1 + aε) S(c + δ) P(x + δ)]  widened by kTiny.
// To first order, away from x = 0 and the spot cutoff, that is
//     |float - double| <= value * (aε + s δ / N.H + e δ / c),
// s the shininess, e the spot exponent: pow multiplies the relative error of its base
// by the exponent. Near the cutoff the interval holds both 0 and c^e: either answer is
// right. The constants are at least twice the largest errors the RandomInputs test
// measures (it checks that margin), and they cover a first-order count of the
// roundings, all falling the same way: about 10ε for a cosine (normalize, then dot)
// and 19ε on the longest product path (a spot light's specular term). The numbers
// are in docs/PRECISION.md.
constexpr double kCosineError = 12.0 * kEps;  // δ: measured at most 3.3ε
constexpr double kProductUlps = 24.0;         // a: measured at most 6.4ε (color * atten)
// Results under float's normal range (1.2e-38) lose relative precision; below this
// absolute level any difference is accepted.
constexpr double kTiny = 1e-36;

struct Interval {
    double lo, hi;
};

// The bound on one term; dx is the error allowed in x (N.L or N.H).
Interval termBound(double a, double c, const Problem& p, double x, double dx,
                   double exponent) {
    const double dc = kCosineError;
    double sLo = 1.0, sHi = 1.0;
    if (p.kind == Kind::Spot) {
        sLo = ref::spot(c - dc, p.cosCutoff, p.spotExponent);
        sHi = ref::spot(c + dc, p.cosCutoff, p.spotExponent);
    }
    return {a * (1.0 - kProductUlps * kEps) * sLo * ref::power(x - dx, exponent) - kTiny,
            a * (1.0 + kProductUlps * kEps) * sHi * ref::power(x + dx, exponent) + kTiny};
}

// The error allowed in N.H: H = (L + E) / |L + E| turns an error in L into an error
// in H divided by |L + E|, so it grows where L nears -E.
double halfVectorError(const Reference& r) {
    return kCosineError * (1.0 + 1.0 / r.halfLength);
}

// The share of the bound a float value uses: |f - r| / (distance from r to the bound
// on that side). Above 1 means out of bounds.
double boundUse(double f, double r, Interval b) {
    if (f == r) return 0.0;
    const double room = f >= r ? b.hi - r : r - b.lo;
    return std::abs(f - r) / room;
}

// ---------------------------------------------------------------------------------
// Random inputs. mt19937 is bit-portable; the doubles are built from its raw bits (the
// 53-bit recipe of genrand_res53), and every draw is its own statement (the order in
// which function arguments are evaluated differs between GCC and Clang), so that the
// inputs depend on neither the compiler nor the standard library (only libm's exp,
// log, sin and cos could still differ between C libraries).
class Random {
public:
    explicit Random(std::uint32_t seed) : engine_(seed) {}
    double uniform() {  // [0, 1)
        const double hi = static_cast<double>(engine_() >> 5);
        const double lo = static_cast<double>(engine_() >> 6);
        return (hi * 67108864.0 + lo) / 9007199254740992.0;
    }
    double uniform(double a, double b) { return a + (b - a) * uniform(); }
    double logUniform(double a, double b) {
        return std::exp(uniform(std::log(a), std::log(b)));
    }
    dvec3 onSphere() {  // uniform over the unit sphere (Archimedes)
        const double z = uniform(-1.0, 1.0), phi = uniform(0.0, 2.0 * std::numbers::pi);
        const double r = std::sqrt(std::max(0.0, 1.0 - z * z));
        return dvec3(r * std::cos(phi), r * std::sin(phi), z);
    }
    vec3 unitFloat() { return vec3(onSphere()); }
    dvec3 inBox(dvec3 lo, dvec3 hi) {
        const double x = uniform(lo.x, hi.x);
        const double y = uniform(lo.y, hi.y);
        const double z = uniform(lo.z, hi.z);
        return dvec3(x, y, z);
    }
    vec3 color(double top) { return vec3(inBox(dvec3(0.0), dvec3(top))); }

private:
    std::mt19937 engine_;
};

Problem randomProblem(Random& rng, Kind kind) {
    Problem p;
    p.kind = kind;
    p.normal = rng.unitFloat();
    p.toEye = rng.unitFloat();
    p.towardsLight = rng.unitFloat();
    // Positions are made in double and rounded once: no float is widened back here
    // (GCC 12's vectorizer was seen to widen such a float as the unrounded double).
    const dvec3 surface = rng.inBox(dvec3(-10.0), dvec3(10.0));
    const double distance = rng.logUniform(1e-3, 1e3);
    const dvec3 towardsLight = rng.onSphere();
    p.surfacePosition = vec3(surface);
    p.lightPosition = vec3(surface + distance * towardsLight);
    p.attenuation = vec3(rng.inBox(dvec3(0.0), dvec3(2.0, 1.0, 1.0)));
    // Aim the spot near the surface point so that both sides of the cutoff are hit.
    const double scatter = rng.uniform(0, 2);
    p.spotDirection = vec3(ref::unit(-towardsLight + scatter * rng.onSphere()));
    p.cosCutoff = std::cos(static_cast<float>(rng.uniform(0, 90)) * 0.017453292f);
    p.spotExponent = rng.uniform() < 0.2 ? 0.0f : static_cast<float>(rng.uniform(0, 128));
    p.color = rng.color(2.0);
    p.diffuse = rng.color(1.0);
    p.specular = rng.color(1.0);
    const double pick = rng.uniform();
    p.shininess = pick < 0.05 ? 0.0f : static_cast<float>(rng.logUniform(1e-2, 1e3));
    return p;
}

// Checks float results against the reference and the bound, keeps the largest share
// of the bound used, and reports the first few failures. Errors are also kept scaled
// by the term's scale A = color * atten * k (per unit of light times material: the
// error in an image where A = 1), per shininess band, for the lights without a spot
// (the spot factor's own error is measured apart).
constexpr int kBands = 5;  // shininess 0, (0, 1), [1, 10), [10, 100), [100, 1000]
int bandOf(float s) { return s == 0.0f ? 0 : s < 1.0f ? 1 : s < 10.0f ? 2 : s < 100.0f ? 3 : 4; }

struct Check {
    double diffuseUse = 0.0, specularUse = 0.0;
    double diffuseErr = 0.0;                    // max |float - double| / A
    double specularErr[kBands] = {};            // the same, per shininess band
    double worstShininess[kBands] = {}, worstNDotH[kBands] = {}, worstHalf[kBands] = {};
    int failures = 0;

    void add(const Problem& p) {
        const sh::LightTerms f = floatTerms(p);
        const Reference r = reference(p);
        for (int i = 0; i < 3; ++i) {
            const double light = double(p.color[i]) * r.atten;
            const Interval db =
                termBound(light * p.diffuse[i], r.c, p, r.nDotL, kCosineError, 1.0);
            const Interval sb = r.hasHalfVector
                ? termBound(light * p.specular[i], r.c, p, r.nDotH, halfVectorError(r),
                            p.shininess)
                : Interval{0.0, 0.0};
            const double du = boundUse(f.diffuse[i], r.diffuse[i], db);
            const double su = boundUse(f.specular[i], r.specular[i], sb);
            diffuseUse = std::max(diffuseUse, du);
            specularUse = std::max(specularUse, su);
            if (!(du <= 1.0 && su <= 1.0) && ++failures <= 5) {
                ADD_FAILURE() << "kind " << int(p.kind) << " channel " << i
                              << ": diffuse " << f.diffuse[i] << " vs " << r.diffuse[i]
                              << " in [" << db.lo << ", " << db.hi << "], specular "
                              << f.specular[i] << " vs " << r.specular[i] << " in ["
                              << sb.lo << ", " << sb.hi << "], shininess "
                              << p.shininess << ", N.L " << r.nDotL << ", N.H "
                              << r.nDotH << ", -L.D " << r.c;
            }
            if (p.kind == Kind::Spot) continue;
            const double da = light * p.diffuse[i], sa = light * p.specular[i];
            if (da > 0.0)
                diffuseErr = std::max(diffuseErr, std::abs(f.diffuse[i] - r.diffuse[i]) / da);
            const int b = bandOf(p.shininess);
            const double se = sa > 0.0 ? std::abs(f.specular[i] - r.specular[i]) / sa : 0.0;
            if (se > specularErr[b]) {
                specularErr[b] = se;
                worstShininess[b] = p.shininess;
                worstNDotH[b] = r.nDotH;
                worstHalf[b] = r.halfLength;
            }
        }
    }
};

// ---------------------------------------------------------------------------------
// The float compile agrees with the double reference within the bound, over 200,000
// random problems: 50,000 of each light kind. It prints what it measured.
TEST(ShadingPrecision, RandomInputs) {
    Random rng(20240607u);
    Check check;
    double cosineErr = 0.0, productErr = 0.0;  // in units of ε
    double spotErr = 0.0, spotExponent = 0.0, spotCosine = 0.0;
    const Kind kinds[] = {Kind::Directional, Kind::Point, Kind::Attenuated, Kind::Spot};
    for (int i = 0; i < 200000; ++i) {
        const Problem p = randomProblem(rng, kinds[i % 4]);
        check.add(p);

        // The constants of the bound, measured on the float code's own intermediates.
        const sh::LightSample light = floatLight(p);
        const Reference r = reference(p);
        const vec3 h = glm::normalize(light.toLight + p.toEye);
        const double hScale = halfVectorError(r) / kCosineError;
        cosineErr = std::max({cosineErr,
                              std::abs(glm::dot(p.normal, light.toLight) - r.nDotL) / kEps,
                              std::abs(glm::dot(p.normal, h) - r.nDotH) / kEps / hScale});
        if (p.kind == Kind::Spot) {
            cosineErr = std::max(
                cosineErr, std::abs(glm::dot(-light.toLight, p.spotDirection) - r.c) / kEps);
            const double exact = double(p.color.x) * r.atten;
            const double e = std::abs(light.intensity.x / exact - r.spot);
            if (exact > 1e-30 && std::abs(r.c - p.cosCutoff) > kCosineError && e > spotErr) {
                spotErr = e;
                spotExponent = p.spotExponent;
                spotCosine = r.c;
            }
        } else {
            for (int c = 0; c < 3; ++c) {
                const double exact = double(p.color[c]) * r.atten;
                if (exact > 1e-30)
                    productErr = std::max(productErr,
                                          std::abs(light.intensity[c] - exact) / exact / kEps);
            }
        }
    }
    std::printf("[ measured ] max |N.L|,|N.H|,|-L.D| error %.2f eps; max intensity error "
                "%.2f eps relative\n", cosineErr, productErr);
    std::printf("[ measured ] max |float - double| / A: diffuse %.3g\n", check.diffuseErr);
    const char* bands[kBands] = {"0", "(0,1)", "[1,10)", "[10,100)", "[100,1000]"};
    for (int b = 0; b < kBands; ++b)
        std::printf("[ measured ] max |float - double| / A: specular, shininess %-10s %.3g "
                    "(at shininess %.4g, N.H %.6f, |L+E| %.3g)\n", bands[b],
                    check.specularErr[b], check.worstShininess[b], check.worstNDotH[b],
                    check.worstHalf[b]);
    std::printf("[ measured ] max spot factor error %.3g (exponent %.4g, -L.D %.6f), away "
                "from the cutoff\n", spotErr, spotExponent, spotCosine);
    std::printf("[ measured ] largest share of the bound used: diffuse %.3f, specular "
                "%.3f\n", check.diffuseUse, check.specularUse);
    EXPECT_EQ(check.failures, 0);
    // The margin: the constants are twice what was measured.
    EXPECT_LE(cosineErr, kCosineError / kEps / 2.0);
    EXPECT_LE(productErr, kProductUlps / 2.0);
}

// ---------------------------------------------------------------------------------
// shading/float_pow.h, the C++ compile's pow: within half an ulp of x^y (the float
// nearest the double-precision power), over the cosines the formula raises (uniform in
// (0, 1], and crowded towards 1 where highlights are, 2^-24 to 1 below it) and
// exponents from 1e-3 to 1e9, log-uniform; plus the stated special values.
float ulpDistance(float a, float b) {
    const auto bits = [](float f) { return static_cast<std::int64_t>(std::bit_cast<std::int32_t>(f)); };
    return static_cast<float>(std::llabs(bits(a) - bits(b)));
}

TEST(ShadingPow, IsTheNearestFloatToTheTruePower) {
    std::mt19937 rng(20261214u);
    std::uniform_real_distribution<float> unit(0.0f, 1.0f);
    long samples = 0, nearest = 0, sameAsStd = 0;
    float worst = 0.0f;
    auto check = [&](float x, float y) {
        const float ours = sh::pow(x, y);
        const float exact = static_cast<float>(std::pow(static_cast<double>(x), static_cast<double>(y)));
        const float ulps = ulpDistance(ours, exact);
        worst = std::max(worst, ulps);
        ++samples;
        nearest += ulps == 0.0f;
        sameAsStd += ours == std::pow(x, y);
        ASSERT_LE(ulps, 1.0f) << "pow(" << x << ", " << y << ") = " << ours << ", nearest float " << exact;
    };
    for (int i = 0; i < 300000; ++i) {
        const float y = std::exp(std::log(1e-3f) + unit(rng) * (std::log(1e9f) - std::log(1e-3f)));
        check(unit(rng), y);
        check(1.0f - std::ldexp(unit(rng), -static_cast<int>(unit(rng) * 24.0f)), y);
    }
    std::printf("[ measured ] pow: %ld samples, %ld the nearest float (%.4f%%), worst %.0f ulp; "
                "std::pow gives the same float for %.4f%%\n", samples, nearest, 100.0 * nearest / samples, worst,
                100.0 * sameAsStd / samples);
    // The double method's error is far below half an ulp: rounding to the nearest float
    // can only go the other way for a power within ~2^-50 of a midpoint.
    EXPECT_GE(nearest, samples - samples / 100000);

    EXPECT_EQ(sh::pow(0.0f, 0.0f), 1.0f);
    EXPECT_EQ(sh::pow(0.3f, 0.0f), 1.0f);
    EXPECT_EQ(sh::pow(0.0f, 2.0f), 0.0f);
    EXPECT_EQ(sh::pow(1.0f, 1e9f), 1.0f);
    EXPECT_EQ(sh::pow(1.0f, 3.4e38f), 1.0f);
    EXPECT_EQ(sh::pow(0.5f, 3.4e38f), 0.0f);          // below float's range
    EXPECT_EQ(sh::pow(0.5f, 1.0f), 0.5f);
    EXPECT_EQ(sh::pow(0.5f, 149.0f), 0x1p-149f);      // float's smallest denormal
    EXPECT_EQ(sh::pow(0x1p-140f, 0.5f), 0x1p-70f);    // a denormal base
    EXPECT_EQ(sh::pow(4.0f, 0.5f), 2.0f);
    EXPECT_EQ(sh::pow(2.0f, 127.0f), 0x1p127f);        // the largest power of two
    EXPECT_TRUE(std::isinf(sh::pow(2.0f, 128.0f)));   // beyond float's range
    EXPECT_TRUE(std::isinf(sh::pow(2.0f, 200.0f)));
    EXPECT_TRUE(std::isnan(sh::pow(std::numeric_limits<float>::quiet_NaN(), 2.0f)));
    EXPECT_TRUE(std::isnan(sh::pow(-0.5f, 2.0f)));    // outside the domain: no value
}

// ---------------------------------------------------------------------------------
// Named cases. White light and white materials unless said otherwise.
Problem directional(vec3 normal, vec3 towardsLight, vec3 toEye, float shininess) {
    Problem p;
    p.normal = normal;
    p.towardsLight = towardsLight;
    p.toEye = toEye;
    p.shininess = shininess;
    return p;
}

void expectWithinBound(const Problem& p) {
    Check check;
    check.add(p);
    EXPECT_EQ(check.failures, 0);
}

bool finite(vec3 v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

const vec3 kZ(0.0f, 0.0f, 1.0f);

// L at 60 degrees from N, E = N: N.L = 1/2, N.H = cos 30 degrees, so the lobe at
// shininess 10 is 0.75^5. R.E (Phong) would give 0.5^10, an unnormalized H 1.5^10.
TEST(ShadingFormula, AnalyticBlinnPhong) {
    const vec3 l(std::sqrt(3.0f) / 2.0f, 0.0f, 0.5f);
    const sh::LightTerms t = floatTerms(directional(kZ, l, kZ, 10.0f));
    EXPECT_NEAR(t.diffuse.x, 0.5, 1e-7);
    EXPECT_NEAR(t.specular.x, 0.2373046875, 1e-6);
}

// Light below the horizon (N.L < 0) but N.H > 0: the specular term is not gated on
// N.L > 0, as in the lecture's shader.
TEST(ShadingFormula, SpecularNotGatedOnNDotL) {
    const vec3 l = glm::normalize(vec3(1.0f, 0.0f, -0.2f));
    const Problem p = directional(kZ, l, kZ, 2.0f);
    const sh::LightTerms t = floatTerms(p);
    EXPECT_EQ(t.diffuse, vec3(0.0f));
    EXPECT_GT(t.specular.x, 0.1f);
    expectWithinBound(p);
}

// N.L exactly 0 (light in the tangent plane): no diffuse, and the specular term of
// H = normalize(L + N) at 45 degrees: cos(45)^10 = 1/32.
TEST(ShadingEdges, NDotLExactlyZero) {
    const Problem p = directional(kZ, vec3(1.0f, 0.0f, 0.0f), kZ, 10.0f);
    const sh::LightTerms t = floatTerms(p);
    EXPECT_EQ(t.diffuse, vec3(0.0f));
    EXPECT_NEAR(t.specular.x, 1.0 / 32.0, 1e-7);
    expectWithinBound(p);
}

// L and E mirror images about N: L + E = (0, 0, 1.6) exactly, H = N, N.H = 1, so the
// lobe is exactly 1 at any shininess (an unnormalized H would give 1.6^1000 = inf).
TEST(ShadingEdges, NDotHExactlyOne) {
    const vec3 l(0.6f, 0.0f, 0.8f), e(-0.6f, 0.0f, 0.8f);
    for (float s : {0.0f, 1.0f, 128.0f, 1000.0f}) {
        Problem p = directional(kZ, l, e, s);
        p.specular = vec3(0.25f, 0.5f, 0.75f);
        EXPECT_EQ(floatTerms(p).specular, p.specular) << "shininess " << s;
    }
}

// L = -E: no half vector; the specular term is 0 and finite, the diffuse term as usual.
TEST(ShadingEdges, LightOppositeEye) {
    const vec3 l = glm::normalize(vec3(1.0f, 2.0f, 3.0f));
    for (float s : {0.0f, 10.0f}) {
        const sh::LightTerms t = floatTerms(directional(l, l, -l, s));
        EXPECT_EQ(t.specular, vec3(0.0f)) << "shininess " << s;
        EXPECT_NEAR(t.diffuse.x, 1.0, 1e-6);
    }
}

// Nearly opposite: |L + E| below 1e-6 counts as no half vector, including where
// |L + E|^2 would be a denormal (1e-40: llvmpipe flushes it to 0, and normalize then
// gives inf and NaN);
// just above, H is defined and the term agrees with the reference.
TEST(ShadingEdges, LightNearlyOppositeEye) {
    const vec3 n(1.0f, 0.0f, 0.0f), l(0.0f, 0.0f, 1.0f);
    for (float x : {1e-20f, 2e-7f}) {
        const sh::LightTerms t = floatTerms(directional(n, l, vec3(x, 0.0f, -1.0f), 10.0f));
        EXPECT_EQ(t.specular, vec3(0.0f)) << "|L+E| " << x;
    }
    const Problem p = directional(n, l, vec3(1e-5f, 0.0f, -1.0f), 10.0f);
    const sh::LightTerms t = floatTerms(p);
    EXPECT_TRUE(finite(t.specular));
    EXPECT_NEAR(t.specular.x, 1.0, 1e-6);  // H = (1, 0, 0) = N
    expectWithinBound(p);
}

// pow(0, 0) and negative N.H: the lobe is 1 at shininess 0 whatever N.H is, and 0 for
// N.H <= 0 at positive shininess (never NaN, never the sign of an even power).
TEST(ShadingEdges, ShininessZeroAndNonPositiveNDotH) {
    // N.H exactly 0: H = normalize(1, 1, 0) lies in the tangent plane.
    const Problem tangent = directional(kZ, vec3(1.0f, 0.0f, 0.0f), vec3(0.0f, 1.0f, 0.0f), 0.0f);
    EXPECT_EQ(floatTerms(tangent).specular, vec3(1.0f));
    Problem sharp = tangent;
    sharp.shininess = 10.0f;
    EXPECT_EQ(floatTerms(sharp).specular, vec3(0.0f));
    // N.H = -0.8: L = E below the surface.
    const vec3 below(0.6f, 0.0f, -0.8f);
    EXPECT_EQ(floatTerms(directional(kZ, below, below, 0.0f)).specular, vec3(1.0f));
    for (float s : {2.5f, 10.0f})
        EXPECT_EQ(floatTerms(directional(kZ, below, below, s)).specular, vec3(0.0f)) << s;
    EXPECT_EQ(sh::specularLobe(0.0f, 0.0f), 1.0f);
    EXPECT_EQ(sh::specularLobe(-1.0f, 0.0f), 1.0f);
    EXPECT_EQ(sh::specularLobe(0.0f, 1e-3f), 0.0f);
}

// Grazing light and grazing eye: N.L and N.E from 1e-7 to 1e-3, either side of the
// surface. A grazing light seen from the opposite grazing eye gives H = N: a full
// highlight.
TEST(ShadingEdges, Grazing) {
    for (float t : {1e-7f, 1e-5f, 1e-3f, -1e-5f}) {
        const vec3 l = glm::normalize(vec3(1.0f, 0.0f, t));
        for (const vec3 e : {glm::normalize(vec3(-1.0f, 0.0f, t)),
                             glm::normalize(vec3(0.0f, 1.0f, t)), kZ})
            for (float s : {0.5f, 10.0f, 1000.0f}) expectWithinBound(directional(kZ, l, e, s));
    }
    const vec3 l = glm::normalize(vec3(1.0f, 0.0f, 1e-3f));
    const vec3 e = glm::normalize(vec3(-1.0f, 0.0f, 1e-3f));
    EXPECT_NEAR(floatTerms(directional(kZ, l, e, 100.0f)).specular.x, 1.0, 1e-5);
}

// Attenuation is 1 / (c0 + c1 d + c2 d^2): exact values at d = 2, and the extreme
// distances 1e-3 and 1e3 within kProductUlps of the reference.
TEST(ShadingEdges, Attenuation) {
    EXPECT_EQ(sh::quadraticAttenuation(vec3(0.0f, 0.0f, 1.0f), 2.0f), 0.25f);
    EXPECT_EQ(sh::quadraticAttenuation(vec3(0.0f, 1.0f, 0.0f), 2.0f), 0.5f);
    EXPECT_EQ(sh::quadraticAttenuation(vec3(1.0f, 0.0f, 0.0f), 2.0f), 1.0f);
    EXPECT_FLOAT_EQ(sh::quadraticAttenuation(vec3(1.0f, 1.0f, 1.0f), 2.0f), 1.0f / 7.0f);

    const vec3 surface(0.5f, -2.0f, 3.0f), direction = glm::normalize(vec3(1.0f, 2.0f, -2.0f));
    const vec3 coefficients[] = {vec3(0.0f, 0.0f, 1.0f), vec3(0.0f, 1.0f, 0.0f),
                                 vec3(1.0f, 0.0f, 0.0f), vec3(0.5f, 0.25f, 0.125f)};
    for (float d : {1e-3f, 1e3f}) {
        for (const vec3 k : coefficients) {
            Problem p;
            p.kind = Kind::Attenuated;
            p.surfacePosition = surface;
            p.lightPosition = surface + d * direction;
            p.attenuation = k;
            const sh::LightSample light = floatLight(p);
            const Reference r = reference(p);
            EXPECT_NEAR(light.intensity.x, r.atten, kProductUlps * kEps * r.atten)
                << "d " << d << ", k " << k.x << " " << k.y << " " << k.z;
            EXPECT_NEAR(glm::length(dvec3(light.toLight) - r.toLight), 0.0, kCosineError);
        }
    }
}

// Attenuation (1, 0, 0) is exactly 1, so the attenuated light equals the plain one.
TEST(ShadingEdges, UnitAttenuationChangesNothing) {
    const vec3 position(1.0f, 2.0f, 3.0f), color(0.3f, 0.6f, 0.9f), surface(-1.0f, 0.5f, 0.0f);
    const sh::LightSample plain = sh::pointLight(position, color, surface);
    const sh::LightSample attenuated =
        sh::attenuatedPointLight(position, color, vec3(1.0f, 0.0f, 0.0f), surface);
    EXPECT_EQ(plain.toLight, attenuated.toLight);
    EXPECT_EQ(plain.intensity, attenuated.intensity);
    EXPECT_EQ(plain.intensity, color);
    const sh::LightSample sun = sh::directionalLight(kZ, color);
    EXPECT_EQ(sun.toLight, kZ);
    EXPECT_EQ(sun.intensity, color);
}

// A spot without attenuation is the point light's sample times the falloff: the same
// bits as spotLight with attenuation (1, 0, 0) while the color is below the radiance
// limit, and a brighter color is not limited before the falloff scales it (the shader's
// unattenuated spot always took it so; the tracer took spotLight, which limits first).
TEST(ShadingEdges, UnattenuatedSpotIsThePointLightTimesTheFalloff) {
    const vec3 position(0.3f, -0.2f, 5.0f), surface(1.0f, 1.0f, 0.0f), down(0.0f, 0.0f, -1.0f);
    const float cosCutoff = 0.9f, exponent = 20.0f;
    const vec3 huge(3e38f);  // a legal color, above the radiance limit of 1e30
    for (const vec3 color : {vec3(0.5f, 0.25f, 0.9f), huge}) {
        const sh::LightSample point = sh::pointLight(position, color, surface);
        const sh::LightSample spot = sh::unattenuatedSpotLight(position, down, cosCutoff, exponent, color, surface);
        const float falloff = sh::spotFalloff(down, point.toLight, cosCutoff, exponent);
        ASSERT_GT(falloff, 0.0f);
        ASSERT_LT(falloff, 1.0f);
        EXPECT_EQ(spot.toLight, point.toLight);
        EXPECT_EQ(spot.intensity, color * falloff);
        const sh::LightSample withUnit = sh::spotLight(position, down, cosCutoff, exponent, color,
                                                       vec3(1.0f, 0.0f, 0.0f), surface);
        if (color == huge) {
            EXPECT_EQ(withUnit.intensity, vec3(1e30f) * falloff);  // limited, then scaled
        } else {
            EXPECT_EQ(withUnit.intensity, spot.intensity);
        }
    }
}

// One light's step of the sum: the running sum plus the light's Blinn-Phong terms.
TEST(ShadingFormula, AddLightIsTheSumPlusTheLightsTerms) {
    sh::LightTerms total;
    total.diffuse = vec3(0.1f, 0.2f, 0.3f);
    total.specular = vec3(0.05f);
    const sh::LightSample light = sh::directionalLight(glm::normalize(vec3(0.2f, 0.3f, 1.0f)), vec3(0.8f));
    const vec3 normal = glm::normalize(vec3(0.1f, -0.1f, 1.0f)), toEye(0.0f, 0.0f, 1.0f);
    const sh::LightTerms terms = sh::blinnPhong(light, normal, toEye, vec3(0.5f), vec3(0.4f), 30.0f);
    const sh::LightTerms step = sh::addLight(total, light, normal, toEye, vec3(0.5f), vec3(0.4f), 30.0f);
    EXPECT_EQ(step.diffuse, total.diffuse + terms.diffuse);
    EXPECT_EQ(step.specular, total.specular + terms.specular);
}

// The spot: c = -L.D against the cutoff. A point exactly on the cutoff is inside;
// the next float up is outside. Exponent 0 gives 1 inside, including at c = 0 with a
// 90 degree cutoff, where pow(0, 0) would be undefined.
TEST(ShadingEdges, SpotCutoffAndExponent) {
    const vec3 down(0.0f, 0.0f, -1.0f);
    const vec3 l(0.6f, 0.0f, 0.8f);  // c = 0.8f exactly
    EXPECT_FLOAT_EQ(sh::spotFalloff(down, l, 0.8f, 10.0f), std::pow(0.8f, 10.0f));
    EXPECT_EQ(sh::spotFalloff(down, l, std::nextafter(0.8f, 1.0f), 10.0f), 0.0f);
    EXPECT_EQ(sh::spotFalloff(down, l, 0.8f, 0.0f), 1.0f);
    EXPECT_EQ(sh::spotFalloff(down, -l, 0.5f, 0.0f), 0.0f);  // c = -0.8: behind the spot
    const vec3 side(1.0f, 0.0f, 0.0f);                        // c = 0 exactly
    const float cos90 = std::cos(90.0f * 0.017453292f);       // -4.4e-8
    EXPECT_EQ(sh::spotFalloff(down, side, cos90, 0.0f), 1.0f);
    EXPECT_EQ(sh::spotFalloff(down, side, cos90, 2.0f), 0.0f);

    // Through spotLight: the cutoff set to the very c the light computes.
    Problem p;
    p.kind = Kind::Spot;
    p.lightPosition = vec3(0.3f, -0.2f, 5.0f);
    p.surfacePosition = vec3(1.0f, 1.0f, 0.0f);
    p.spotDirection = down;
    p.spotExponent = 20.0f;
    p.color = vec3(0.5f);
    p.attenuation = vec3(1.0f, 0.5f, 0.0f);
    const vec3 toLight = sh::pointLight(p.lightPosition, p.color, p.surfacePosition).toLight;
    p.cosCutoff = glm::dot(-toLight, p.spotDirection);
    const sh::LightSample on = floatLight(p);
    const Reference r = reference(p);
    EXPECT_NEAR(on.intensity.x, 0.5 * r.atten * std::pow(r.c, 20.0), 1e-6);
    p.cosCutoff = std::nextafter(p.cosCutoff, 1.0f);
    EXPECT_EQ(floatLight(p).intensity, vec3(0.0f));
}

// Sums: no light is zero, terms add part by part, and ambient and emission are added
// as-is (all values exact in float, so the sums are exact).
TEST(ShadingFormula, SumsAndFinalColor) {
    const sh::LightTerms none = sh::noLight();
    EXPECT_EQ(none.diffuse, vec3(0.0f));
    EXPECT_EQ(none.specular, vec3(0.0f));
    sh::LightTerms a, b;
    a.diffuse = vec3(0.5f, 0.25f, 0.125f);
    a.specular = vec3(1.0f, 2.0f, 4.0f);
    b.diffuse = vec3(0.25f);
    b.specular = vec3(0.0625f);
    const sh::LightTerms sum = sh::addTerms(sh::addTerms(none, a), b);
    EXPECT_EQ(sum.diffuse, vec3(0.75f, 0.5f, 0.375f));
    EXPECT_EQ(sum.specular, vec3(1.0625f, 2.0625f, 4.0625f));
    const vec3 ambient(0.2f, 0.0f, 0.0f), emission(0.0f, 0.0f, 0.5f);
    EXPECT_EQ(sh::shadedColor(ambient, emission, none), ambient + emission);
    EXPECT_EQ(sh::shadedColor(vec3(0.0f), vec3(0.0f), sum), sum.diffuse + sum.specular);
}

// ---------------------------------------------------------------------------------
// The guards of docs/PRECISION.md section 7: inputs the scene language allows where the
// formula has no value or float has no room. Each case was NaN or infinite before its
// guard; now it is finite and takes the stated convention.

bool finiteTerms(const sh::LightTerms& t) { return finite(t.diffuse) && finite(t.specular); }

const vec3 kFloatMax(std::numeric_limits<float>::max());

// A light exactly at the surface point, and closer to it than 1e-18: no direction, so
// L = 0 and no light, for every kind of point light and every attenuation (c0 = 0
// included, where 1/(c0 + c1 d + c2 d^2) is 1/0 at d = 0). Both terms are exactly 0.
TEST(ShadingGuards, LightAtTheSurfacePointAddsNothing) {
    const vec3 surface(0.5f, -2.0f, -3.0f);
    const vec3 nearby[] = {surface, surface + vec3(1e-19f, 0.0f, 0.0f),
                           surface + vec3(5e-19f, -5e-19f, 5e-19f)};
    const vec3 attenuations[] = {vec3(1.0f, 0.0f, 0.0f), vec3(0.0f, 0.0f, 1.0f),
                                 vec3(0.0f, 1.0f, 0.0f), vec3(1e-30f, 0.0f, 1.0f)};
    for (const vec3 light : nearby) {
        Problem p;
        p.kind = Kind::Point;
        p.lightPosition = light;
        p.surfacePosition = surface;
        p.normal = kZ;
        p.toEye = kZ;
        p.shininess = 10.0f;
        p.spotDirection = vec3(0.0f, 0.0f, -1.0f);
        p.cosCutoff = -1.0f;
        const sh::LightSample plain = floatLight(p);
        EXPECT_EQ(plain.toLight, vec3(0.0f));
        EXPECT_EQ(plain.intensity, vec3(0.0f));
        for (const vec3 k : attenuations) {
            p.attenuation = k;
            for (Kind kind : {Kind::Point, Kind::Attenuated, Kind::Spot}) {
                p.kind = kind;
                for (float s : {0.0f, 10.0f}) {
                    p.shininess = s;
                    const sh::LightTerms t = floatTerms(p);
                    EXPECT_EQ(t.diffuse, vec3(0.0f)) << int(kind) << " c0 " << k.x;
                    EXPECT_EQ(t.specular, vec3(0.0f)) << int(kind) << " c0 " << k.x;
                }
            }
        }
    }
    // Just beyond the threshold the light has a direction again: straight up here, so
    // N.L = 1 and, with c0 = 0, an attenuation of 1/d^2 = 1e34, limited to 1e30.
    Problem p;
    p.kind = Kind::Attenuated;
    p.surfacePosition = vec3(0.0f);
    p.lightPosition = vec3(0.0f, 0.0f, 1e-17f);
    p.attenuation = vec3(0.0f, 0.0f, 1.0f);
    p.normal = kZ;
    p.toEye = kZ;
    const sh::LightSample light = floatLight(p);
    EXPECT_LT(glm::length(light.toLight - kZ), 1e-6f);  // normalize rounds (to 1 - 6e-8 here)
    EXPECT_EQ(light.intensity, vec3(sh::largestRadiance));
    EXPECT_NEAR(floatTerms(p).diffuse.x, 1e30, 1e24);
}

// 1/(c0 + c1 d + c2 d^2) with a denominator of 0, or one that underflows (c2 d^2 =
// 1e-40 is a denormal, flushed to 0 by llvmpipe): largestRadiance, never 1/0. Above the
// threshold the plain quotient.
TEST(ShadingGuards, AttenuationHasNoPole) {
    EXPECT_EQ(sh::quadraticAttenuation(vec3(0.0f, 0.0f, 1.0f), 0.0f), sh::largestRadiance);
    EXPECT_EQ(sh::quadraticAttenuation(vec3(0.0f, 1.0f, 0.0f), 0.0f), sh::largestRadiance);
    EXPECT_EQ(sh::quadraticAttenuation(vec3(0.0f, 0.0f, 1.0f), 1e-20f), sh::largestRadiance);
    EXPECT_EQ(sh::quadraticAttenuation(vec3(0.0f, 1.0f, 0.0f), 1e-31f), sh::largestRadiance);
    EXPECT_EQ(sh::quadraticAttenuation(vec3(0.0f, 1.0f, 0.0f), 4e-30f), 1.0f / 4e-30f);
    EXPECT_EQ(sh::quadraticAttenuation(vec3(0.0f, 0.0f, 1.0f), 1e-10f), 1.0f / (1e-10f * 1e-10f));
    // The smallest c0 the parser accepts (3e-39, a denormal) at d = 0.
    EXPECT_EQ(sh::quadraticAttenuation(vec3(3e-39f, 0.0f, 0.0f), 0.0f), sh::largestRadiance);
}

// Colors and intensities up to float's maximum (the scene language allows them): the
// products and sums are limited to largestRadiance = 1e30 instead of overflowing, so a
// zero factor after them gives 0, not NaN, and values below the limit keep their bits.
TEST(ShadingGuards, RadianceIsLimitedNotInfinite) {
    const float big = std::numeric_limits<float>::max();
    // color * kd overflows; times N.L = 1, and times N.L = 0.
    Problem p = directional(kZ, kZ, kZ, 10.0f);
    p.color = kFloatMax;
    p.diffuse = vec3(10.0f, 0.0f, 1.0f);
    p.specular = vec3(0.0f, 10.0f, 1.0f);
    sh::LightTerms t = floatTerms(p);
    EXPECT_EQ(t.diffuse, vec3(sh::largestRadiance, 0.0f, sh::largestRadiance));
    EXPECT_EQ(t.specular, vec3(0.0f, sh::largestRadiance, sh::largestRadiance));
    p.towardsLight = vec3(1.0f, 0.0f, 0.0f);  // N.L = 0 exactly
    EXPECT_EQ(floatTerms(p).diffuse, vec3(0.0f));
    // color * atten overflows (c0 = 1e-30), the spot factor is 0 outside the cone.
    Problem spot;
    spot.kind = Kind::Spot;
    spot.surfacePosition = vec3(0.0f);
    spot.lightPosition = vec3(0.0f, 0.0f, 1.0f);
    spot.attenuation = vec3(1e-30f, 0.0f, 0.0f);
    spot.color = kFloatMax;
    spot.spotDirection = vec3(1.0f, 0.0f, 0.0f);  // pointing away: -L.D = 0
    spot.cosCutoff = 0.5f;
    spot.normal = kZ;
    spot.toEye = kZ;
    EXPECT_EQ(floatLight(spot).intensity, vec3(0.0f));
    spot.spotDirection = vec3(0.0f, 0.0f, -1.0f);  // straight at the point
    EXPECT_EQ(floatLight(spot).intensity, vec3(sh::largestRadiance));
    EXPECT_TRUE(finiteTerms(floatTerms(spot)));
    // Sums: light after light, and emission + ambient.
    sh::LightTerms hot;
    hot.diffuse = vec3(sh::largestRadiance);
    hot.specular = vec3(sh::largestRadiance);
    sh::LightTerms sum = sh::noLight();
    for (int i = 0; i < 4; ++i) sum = sh::addTerms(sum, hot);
    EXPECT_EQ(sum.diffuse, vec3(sh::largestRadiance));
    EXPECT_EQ(sum.specular, vec3(sh::largestRadiance));
    EXPECT_EQ(sh::shadedColor(vec3(big), vec3(big), sum), vec3(sh::largestRadiance));
    EXPECT_EQ(sh::shadedColor(vec3(big), vec3(big), sh::noLight()), vec3(sh::largestRadiance));
    // Below the limit nothing changes.
    sh::LightTerms warm;
    warm.diffuse = vec3(1e29f);
    warm.specular = vec3(3e29f);
    const sh::LightTerms two = sh::addTerms(warm, warm);
    EXPECT_EQ(two.diffuse, vec3(1e29f) + vec3(1e29f));
    EXPECT_EQ(two.specular, vec3(3e29f) + vec3(3e29f));
    EXPECT_EQ(sh::shadedColor(vec3(1e28f), vec3(2e28f), two),
              vec3(2e28f) + vec3(1e28f) + two.diffuse + two.specular);
    EXPECT_EQ(sh::limitRadiance(vec3(0.0f, 1e30f, 1.5e30f)), vec3(0.0f, 1e30f, 1e30f));
}

// A light farther than 1e18 (any finite position is legal): its squared distance
// overflows from 1.8e19 on, where normalize gave 0 (no direction) and c1 d with c1 = 0
// gave 0 * inf = NaN. Now L is the direction to it and d its distance, to rounding,
// and d is limited to 1e38 where the offset itself is longer than any float.
TEST(ShadingGuards, FarLightsKeepTheirDirection) {
    const vec3 surface(0.5f, -2.0f, -3.0f);
    const vec3 fars[] = {vec3(1e30f, 0.0f, 1e30f), vec3(-3e19f, 2e19f, 0.0f), vec3(0.0f, 0.0f, 5e18f)};
    const vec3 attenuations[] = {vec3(2.0f, 0.0f, 0.0f), vec3(1.0f, 0.0f, 1e-38f), vec3(0.0f, 1e-20f, 0.0f)};
    for (const vec3 light : fars) {
        const dvec3 offset = dvec3(light) - dvec3(surface);
        const double d = std::sqrt(glm::dot(offset, offset));
        const sh::LightSample plain = sh::pointLight(light, vec3(1.0f), surface);
        EXPECT_NEAR(glm::length(dvec3(plain.toLight) - offset / d), 0.0, 8.0 * kEps) << light.x;
        EXPECT_NEAR(sh::lightDistance(light, surface), d, 4.0 * kEps * d) << light.x;
        for (const vec3 k : attenuations) {
            const sh::LightSample a = sh::attenuatedPointLight(light, vec3(1.0f), k, surface);
            const double exact = 1.0 / (double(k.x) + double(k.y) * d + double(k.z) * d * d);
            EXPECT_NEAR(a.intensity.x, exact, kProductUlps * kEps * exact) << light.x << ", c " << k.x << " " << k.y;
        }
    }
    // Two points near float's maximum on opposite sides: the offset is longer than any
    // float; the distance is limited to 1e38 and the attenuation is 0, not NaN.
    const float big = std::numeric_limits<float>::max();
    const vec3 corner(big), opposite(-1e19f);
    EXPECT_EQ(sh::lightDistance(corner, opposite), 1e38f);
    const sh::LightSample a = sh::attenuatedPointLight(corner, vec3(1.0f), vec3(1.0f, 0.0f, 1.0f), opposite);
    EXPECT_EQ(a.intensity, vec3(0.0f));
    EXPECT_NEAR(glm::length(dvec3(a.toLight) - dvec3(1.0 / std::sqrt(3.0))), 0.0, 8.0 * kEps);
    // Nearer than 1e18, the plain length, bit for bit.
    EXPECT_EQ(sh::lightDistance(vec3(3.0f, 4.0f, 12.0f), vec3(0.0f)), 13.0f);
    EXPECT_EQ(sh::lightDistance(vec3(1e17f, 0.0f, 0.0f), vec3(0.0f)), glm::length(vec3(1e17f, 0.0f, 0.0f)));
}

// A cosine rounded above 1 counts as 1: the lobe stays in [0, 1] at any exponent. Before,
// (1 + 1.2e-7)^s was 1.13 at s = 1e6 and infinite from s = 7.4e8.
TEST(ShadingGuards, CosineAboveOneIsOne) {
    const float above = std::nextafter(1.0f, 2.0f);
    for (float s : {1.0f, 1e6f, 1e9f, std::numeric_limits<float>::max()}) {
        EXPECT_EQ(sh::cosinePower(above, s), 1.0f) << s;
        EXPECT_EQ(sh::specularLobe(1.0001f, s), 1.0f) << s;
    }
    EXPECT_EQ(sh::cosinePower(1.0f, 1e9f), 1.0f);
    // Below 1 the power as before, down to 0 for a huge exponent.
    EXPECT_EQ(sh::cosinePower(0.5f, 2.0f), 0.25f);
    EXPECT_EQ(sh::cosinePower(std::nextafter(1.0f, 0.0f), std::numeric_limits<float>::max()), 0.0f);
    // The spot factor is a cosine power too.
    EXPECT_EQ(sh::spotFalloff(vec3(0.0f, 0.0f, -1.0f), vec3(0.0f, 0.0f, 1.0001f), 0.5f, 1e9f), 1.0f);
    // Through blinnPhong: a normal a few ulp longer than 1 right at H (N.H > 1), at a
    // shininess near float's maximum, with a zero specular color in one channel (an
    // infinite lobe would make that channel NaN).
    Problem p = directional(vec3(0.0f, 0.0f, 1.0000002f), kZ, kZ, 3e38f);
    p.specular = vec3(0.0f, 0.5f, 1.0f);
    const sh::LightTerms t = floatTerms(p);
    EXPECT_EQ(t.specular, vec3(0.0f, 0.5f, 1.0f));
}

// The text of a file under the source tree, or "" if it cannot be read.
std::string sourceText(const std::string& path) {
    std::ifstream file(SHADECHECK_SOURCE_DIR "/" + path);
    std::stringstream text;
    text << file.rdbuf();
    return text.str();
}

bool isWordChar(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; }

// The .glsl keeps to the common subset: what a C++ compile would accept but GLSL would
// not (or what C++ would silently compute in double) is caught here without a GLSL
// compiler. Lines are checked with their // comments cut off. (Plain scanning rather
// than <regex>, which trips GCC 12's -Wmaybe-uninitialized in sanitizer builds.)
TEST(ShadingSource, StaysInCommonSubset) {
    const std::string text = sourceText("shading/blinn_phong.glsl");
    ASSERT_FALSE(text.empty()) << "cannot read shading/blinn_phong.glsl";
    std::istringstream lines(text);
    std::string line;
    for (int number = 1; std::getline(lines, line); ++number) {
        const std::string code = line.substr(0, line.find("//"));
        const std::string where = "blinn_phong.glsl:" + std::to_string(number) + ": " + line;
        for (const char* bad : {"#", "::", "/*"})
            EXPECT_EQ(code.find(bad), std::string::npos) << "'" << bad << "' in " << where;
        for (std::size_t i = 0; i < code.size(); ++i) {
            if (code[i] == '&') {
                const bool pair = (i + 1 < code.size() && code[i + 1] == '&')
                                  || (i > 0 && code[i - 1] == '&');
                EXPECT_TRUE(pair) << "reference (or bitwise and) in " << where;
            }
            if (i > 0 && isWordChar(code[i - 1])) continue;
            if (std::isalpha(static_cast<unsigned char>(code[i])) || code[i] == '_') {
                std::size_t j = i;
                while (j < code.size() && isWordChar(code[j])) ++j;
                const std::string word = code.substr(i, j - i);
                EXPECT_TRUE(word != "auto" && word != "in" && word != "out" && word != "inout")
                    << "'" << word << "' in " << where;
                // Straight-line code, so the C++ compile vectorizes (the file's rules).
                EXPECT_TRUE(word != "if" && word != "else" && word != "for" && word != "while")
                    << "'" << word << "' (a branch or loop) in " << where;
            }
            // A number: digits, maybe a point and digits, maybe an exponent. If it has
            // a point or an exponent it is a floating literal and needs the f.
            const bool digit = std::isdigit(static_cast<unsigned char>(code[i]));
            const bool point = code[i] == '.' && i + 1 < code.size()
                               && std::isdigit(static_cast<unsigned char>(code[i + 1]));
            if (!digit && !point) continue;
            std::size_t j = i;
            bool floating = false;
            while (j < code.size() && std::isdigit(static_cast<unsigned char>(code[j]))) ++j;
            if (j < code.size() && code[j] == '.') {
                floating = true;
                ++j;
                while (j < code.size() && std::isdigit(static_cast<unsigned char>(code[j]))) ++j;
            }
            if (j < code.size() && (code[j] == 'e' || code[j] == 'E')) {
                floating = true;
                ++j;
                if (j < code.size() && (code[j] == '+' || code[j] == '-')) ++j;
                while (j < code.size() && std::isdigit(static_cast<unsigned char>(code[j]))) ++j;
            }
            if (floating) {
                EXPECT_TRUE(j < code.size() && (code[j] == 'f' || code[j] == 'F'))
                    << "float literal without f: '" << code.substr(i, j - i) << "' in "
                    << where;
            }
            i = j - 1;
        }
    }
}

// glsl_check_main.frag, the main() that the GLSL check compiles, calls every function
// of the .glsl (a definition is a line that starts with its return type).
TEST(ShadingSource, GlslCheckCallsEveryFunction) {
    const std::string formulas = sourceText("shading/blinn_phong.glsl");
    const std::string main = sourceText("shading/glsl_check_main.frag");
    ASSERT_FALSE(formulas.empty() || main.empty());
    std::istringstream lines(formulas);
    std::string line;
    int functions = 0;
    while (std::getline(lines, line)) {
        for (const std::string type : {"float ", "vec3 ", "LightSample ", "LightTerms "}) {
            const std::size_t open = line.find('(');
            if (line.rfind(type, 0) != 0 || open == std::string::npos) continue;
            const std::string name = line.substr(type.size(), open - type.size());
            ++functions;
            EXPECT_NE(main.find(name + "("), std::string::npos) << name;
        }
    }
    EXPECT_EQ(functions, 16);  // so that the scan cannot silently find nothing
}
}  // namespace
