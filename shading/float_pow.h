// pow(float, float) for the C++ compile of shading/blinn_phong.glsl, in place of
// std::pow: the same value (the float nearest x^y, to well within an ulp) from
// straight-line arithmetic, so that a loop evaluating the formula over many points
// (raytrace/ shades a packet of 16 rays at once) vectorizes; a call into libm does not.
// Every operation is an IEEE float or double add, multiply, divide, conversion or bit
// operation, with no fused multiply-add (-ffp-contract=off): a lane of a vectorized
// loop computes exactly the bits the scalar code does.
//
// The method, in double precision (53 bits, so float's 24 come out right), with two
// small tables (the classic table-driven reduction, as in glibc's log and exp) so that
// each series is short:
//   log2 x = e + log2(1/c) + ln(1 + r) / ln 2, with x = M 2^e, M in [1, 2), c the table
//   point 1 + k/128 nearest M, and r = M (1/c) - 1, |r| <= 2^-8: 8 terms of ln(1 + r).
//   The stored 1/c has at most 29 significant bits, so M (1/c) (24 bits times 29) and r
//   are exact in double, and the table holds log2 of that stored 1/c itself. Points from
//   1.41 up are taken as c/2 with e + 1, so that x just below a power of two (the
//   cosines near 1) is not e + a log2 near 1 that cancels it; c = 1 and c = 2 are exact.
//   x^y = 2^t with t = y log2 x, split as t = n + j/64 + f, n and j integers, |f| <=
//   1/128: 2^n goes into the double's exponent, 2^(j/64) is a table entry and 2^f =
//   exp(f ln 2) takes 7 terms of its Taylor series.
// Each series is cut below 2^-56 of its sum, and the tables are log2 and exp2 in long
// double, rounded once to double. The double result is within a few units of 2^-50
// of x^y (relative), so rounding it to float gives the correctly rounded x^y unless x^y
// lies within that of a midpoint between two floats. tests/test_shading.cpp measures it
// against the double reference.
//
// Domain: base >= 0 (the formula raises only clamped cosines), any exponent >= 0.
// pow(x, 0) = 1, pow(0, y > 0) = 0, pow(1, y) = 1 exactly, NaN for a NaN or negative base;
// results below float's range are 0 and above it infinity.
#pragma once

#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>

namespace shadecheck::shading {

namespace float_pow_detail {

struct Tables {
    double reciprocal[129];   // 1/c_k rounded to 29 significant bits, c_k = 1 + k/128
    double log2Point[129];    // log2(1 / reciprocal[k]), minus 1 from k = 53 (c_k >= 1.41)
    double exp2Fraction[64];  // 2^(j/64)
};

inline Tables makeTables() {
    Tables t{};
    for (int k = 0; k <= 128; ++k) {
        const long double c = 1.0L + k / 128.0L;
        // 1/c to 29 significant bits: 2^28 <= 2^29 / c <= 2^29 for c in [1, 2].
        t.reciprocal[k] = static_cast<double>(std::nearbyint(static_cast<double>(0x1p29L / c))) * 0x1p-29;
        t.log2Point[k] = static_cast<double>(-std::log2(static_cast<long double>(t.reciprocal[k])) - (k >= 53 ? 1 : 0));
    }
    for (int j = 0; j < 64; ++j) t.exp2Fraction[j] = static_cast<double>(std::exp2(j / 64.0L));
    return t;
}

// Built once, before main (nothing computes a power during static initialization);
// the shading loops read it, never write it. Not constexpr: with the table's values
// known, GCC turned its lookups into branches and the packet loop of raytrace/shade.cpp
// stopped vectorizing (the benchmark frame went from 80 to 120 ms).
inline const Tables tables = makeTables();

// log2 of a positive finite float (normal or denormal), in double.
inline double log2Positive(float x) {
    // A denormal has no implicit leading bit: scale it into the normal range first
    // (exact: a power of two).
    const bool denormal = std::bit_cast<std::uint32_t>(x) < 0x00800000u;
    const float normal = denormal ? x * 16777216.0f : x;  // 2^24
    const std::uint32_t bits = std::bit_cast<std::uint32_t>(normal);
    const int biased = static_cast<int>(bits >> 23) - (denormal ? 24 : 0);
    const std::uint32_t fraction = bits & 0x007fffffu;
    const double mantissa = static_cast<double>(std::bit_cast<float>(fraction | 0x3f800000u));  // M in [1, 2)
    // k = round((M - 1) 128): the top 7 fraction bits, rounded by the 8th. 64 bits wide,
    // as the doubles it indexes: GCC vectorizes a table lookup only so (a gather).
    const std::uint32_t rounded = fraction + 0x8000u;
    const std::uint64_t k = rounded >> 16;
    // c_k >= 1.41 (k >= 53) is taken as c_k / 2 with the exponent one up: (k + 75) / 128
    // rounded down is 1 exactly then, else 0. (In integers: a selection between doubles
    // on this condition kept GCC from vectorizing the loop.)
    const int upper = static_cast<int>((rounded + (75u << 16)) >> 23);
    const double exponent = static_cast<double>(biased - 127 + upper);
    const double r = mantissa * tables.reciprocal[k] - 1.0;  // exact, |r| <= 2^-8 (1 + 2^-28)
    // ln(1 + r) = r (1 - r/2 + r^2/3 - ... - r^7/8), innermost first: r^8/9 < 2^-64 r.
    double series = -1.0 / 8.0;
    series = 1.0 / 7.0 + r * series;
    series = -1.0 / 6.0 + r * series;
    series = 1.0 / 5.0 + r * series;
    series = -1.0 / 4.0 + r * series;
    series = 1.0 / 3.0 + r * series;
    series = -1.0 / 2.0 + r * series;
    series = 1.0 + r * series;
    const double lnOnePlusR = r * series;
    return (exponent + tables.log2Point[k]) + lnOnePlusR * 1.4426950408889634;  // 1 / ln 2
}

// 2^t for -1000 <= t < 128 (or NaN), in double.
inline double exp2Bounded(double t) {
    // N = 64 t rounded to an integer: adding 1.5 * 2^52 pushes the fraction out of the
    // double, and N sits in the low bits of the sum. t = N/64 + f, |f| <= 1/128.
    constexpr double shifter = 6755399441055744.0;  // 1.5 * 2^52
    const double shifted = t * 64.0 + shifter;
    const double n64 = shifted - shifter;
    const double r = (t - n64 * (1.0 / 64.0)) * 0.6931471805599453;  // f ln 2, |r| <= 0.0055: r^8/8! < 2^-68
    // exp(r) = 1 + r (1 + r/2 (1 + r/3 (... (1 + r/7)))), innermost first.
    double series = 1.0 + r * (1.0 / 7.0);
    series = 1.0 + r * (1.0 / 6.0) * series;
    series = 1.0 + r * (1.0 / 5.0) * series;
    series = 1.0 + r * (1.0 / 4.0) * series;
    series = 1.0 + r * (1.0 / 3.0) * series;
    series = 1.0 + r * 0.5 * series;
    series = 1.0 + r * series;
    // N = 64 n + j, j in [0, 64): 2^n from n + 1023 in the exponent field (n is within
    // +-1000, so it is normal). In unsigned arithmetic, which wraps where a NaN's bits
    // would overflow a signed one.
    const std::uint64_t sixtyFourths = std::bit_cast<std::uint64_t>(shifted) - std::bit_cast<std::uint64_t>(shifter);
    const std::uint64_t whole = static_cast<std::uint64_t>(static_cast<std::int64_t>(sixtyFourths) >> 6);  // n
    const double scale = std::bit_cast<double>((whole + 1023u) << 52);
    return series * tables.exp2Fraction[sixtyFourths & 63u] * scale;
}

}  // namespace float_pow_detail

inline float pow(float base, float exponent) {
    namespace d = float_pow_detail;
    // t = y log2 x. Below -1000 it is held there (the float result is 0 from -150 on, and
    // 2^n stays a normal double); from 128 on the result is infinite, given as such: a
    // double beyond float's range has no float to convert to in C++. A NaN passes.
    const bool positive = base > 0.0f;
    double t = static_cast<double>(exponent) * d::log2Positive(positive ? base : 1.0f);
    t = t < -1000.0 ? -1000.0 : t;
    const bool overflows = t >= 128.0;
    const float power = static_cast<float>(d::exp2Bounded(overflows ? 0.0 : t));
    const float infinite = std::numeric_limits<float>::infinity();
    const float undefined = std::numeric_limits<float>::quiet_NaN();  // base < 0, or NaN
    return exponent == 0.0f ? 1.0f
                            : (positive ? (overflows ? infinite : power) : (base == 0.0f ? 0.0f : undefined));
}

}  // namespace shadecheck::shading
