// pow(float, float) for the C++ compile of shading/blinn_phong.glsl, in place of
// std::pow: the same value (the float nearest x^y, to well within an ulp) from
// straight-line arithmetic, so that a loop evaluating the formula over many points
// (raytrace/ shades a packet of 16 rays at once) vectorizes; a call into libm does not.
// Every operation is an IEEE float or double add, multiply, divide, conversion or bit
// operation, with no fused multiply-add (-ffp-contract=off): a lane of a vectorized
// loop computes exactly the bits the scalar code does.
//
// The method, in double precision (53 bits, so float's 24 come out right):
//   log2 x = e + ln(m) / ln 2 with x = m 2^e, m in [sqrt(1/2), sqrt(2)), and
//   ln m = 2 atanh(s) = 2 (s + s^3/3 + s^5/5 + ...), s = (m - 1) / (m + 1), |s| <= 0.172;
//   x^y = 2^t with t = y log2 x, split as t = n + f, n an integer, |f| <= 1/2, and
//   2^f = exp(f ln 2) by its Taylor series; 2^n is put into the double's exponent.
// Both series are cut where the next term is below 2^-60 of the sum. The double result
// is within a few units of 2^-50 of x^y (relative), so rounding it to float gives the
// correctly rounded x^y unless x^y lies within that of a midpoint between two floats.
// tests/test_shading.cpp measures it against the double reference.
//
// Domain: base >= 0 (the formula raises only clamped cosines), any exponent >= 0.
// pow(x, 0) = 1, pow(0, y > 0) = 0, pow(1, y) = 1 exactly, NaN for a NaN or negative base;
// results below float's range are 0 and above it infinity.
#pragma once

#include <bit>
#include <cstdint>
#include <limits>

namespace shadecheck::shading {

namespace float_pow_detail {

// log2 of a positive finite float (normal or denormal), in double.
inline double log2Positive(float x) {
    // A denormal has no implicit leading bit: scale it into the normal range first
    // (exact: a power of two).
    const bool denormal = std::bit_cast<std::uint32_t>(x) < 0x00800000u;
    const float normal = denormal ? x * 16777216.0f : x;  // 2^24
    const std::uint32_t bits = std::bit_cast<std::uint32_t>(normal);
    const int biased = static_cast<int>(bits >> 23) - (denormal ? 24 : 0);
    // m in [1, 2), then into [sqrt(1/2), sqrt(2)) so that |s| is smallest.
    const double mantissa =
        static_cast<double>(std::bit_cast<float>((bits & 0x007fffffu) | 0x3f800000u));
    const bool upper = mantissa > 1.4142135623730951;
    const double m = upper ? 0.5 * mantissa : mantissa;
    const double exponent = static_cast<double>(biased - 127) + (upper ? 1.0 : 0.0);
    const double s = (m - 1.0) / (m + 1.0);
    const double s2 = s * s;  // <= 0.0295: s2^12 / 25 < 2^-64
    double series = 1.0 / 23.0;
    series = 1.0 / 21.0 + s2 * series;
    series = 1.0 / 19.0 + s2 * series;
    series = 1.0 / 17.0 + s2 * series;
    series = 1.0 / 15.0 + s2 * series;
    series = 1.0 / 13.0 + s2 * series;
    series = 1.0 / 11.0 + s2 * series;
    series = 1.0 / 9.0 + s2 * series;
    series = 1.0 / 7.0 + s2 * series;
    series = 1.0 / 5.0 + s2 * series;
    series = 1.0 / 3.0 + s2 * series;
    series = 1.0 + s2 * series;
    const double lnM = 2.0 * s * series;
    return exponent + lnM * 1.4426950408889634;  // 1 / ln 2
}

// 2^t for -1000 <= t < 128 (or NaN), in double.
inline double exp2Bounded(double t) {
    // n = t rounded to an integer: adding 1.5 * 2^52 pushes the fraction out of the
    // double, and n sits in the low bits of the sum.
    constexpr double shifter = 6755399441055744.0;  // 1.5 * 2^52
    const double shifted = t + shifter;
    const double n = shifted - shifter;
    const double r = (t - n) * 0.6931471805599453;  // f ln 2, |r| <= 0.347: r^15/15! < 2^-62
    // exp(r) = 1 + r (1 + r/2 (1 + r/3 (... (1 + r/14)))), innermost first.
    double series = 1.0 + r * (1.0 / 14.0);
    series = 1.0 + r * (1.0 / 13.0) * series;
    series = 1.0 + r * (1.0 / 12.0) * series;
    series = 1.0 + r * (1.0 / 11.0) * series;
    series = 1.0 + r * (1.0 / 10.0) * series;
    series = 1.0 + r * (1.0 / 9.0) * series;
    series = 1.0 + r * (1.0 / 8.0) * series;
    series = 1.0 + r * (1.0 / 7.0) * series;
    series = 1.0 + r * (1.0 / 6.0) * series;
    series = 1.0 + r * (1.0 / 5.0) * series;
    series = 1.0 + r * (1.0 / 4.0) * series;
    series = 1.0 + r * (1.0 / 3.0) * series;
    series = 1.0 + r * 0.5 * series;
    series = 1.0 + r * series;
    // 2^n: n + 1023 in the exponent field (n is within +-1000, so it is normal). In
    // unsigned arithmetic, which wraps where a NaN's bits would overflow a signed one.
    const std::uint64_t biased =
        std::bit_cast<std::uint64_t>(shifted) - std::bit_cast<std::uint64_t>(shifter) + 1023u;
    const double scale = std::bit_cast<double>(biased << 52);
    return series * scale;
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
