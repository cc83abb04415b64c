// Exact order statistics of many non-negative doubles without storing them all.
#pragma once

#include <bit>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace shadecheck::compare {

// For x >= 0 the IEEE-754 bit pattern of a double grows with x, so its top 18 bits (sign,
// 11 exponent bits, 6 mantissa bits) name an ordered bucket of relative width 1/64. The
// k-th smallest of N values is found in two passes: count values per bucket (pass 1),
// find the bucket holding rank k, then collect only that bucket's values (pass 2) and
// select within them. The result is exact: the same value a sort of all N would give.
//
// The values are differences of two finite floats, |t - r| in double: 0, or between the
// smallest float step 2^-149 and twice the largest float, below 2^129. Only those
// buckets are counted: 17,792 and one for 0, 71 KiB of counts instead of the 512 KiB
// that every double would need, and a comparison keeps nine histograms (fresh memory
// costs about 7 us per 4 KiB page here, PLATFORM_FACTS.md).
class RankHistogram {
public:
    RankHistogram();

    // The bucket of a value (any double >= 0): its top 18 bits. Inline: it runs once or
    // twice per pixel.
    static std::uint32_t bucketOf(double value) {
        return static_cast<std::uint32_t>(std::bit_cast<std::uint64_t>(value) >> 46);
    }
    // The first and last buckets of nonzero float differences: 2^-149 has the biased
    // exponent 1023 - 149 = 874, and every double below 2^129 one of at most 1151.
    static constexpr std::uint32_t firstCounted = std::uint32_t{874} << 6;
    static constexpr std::uint32_t lastCounted = (std::uint32_t{1151} << 6) | 63;

    // value: 0 or a nonzero difference of two finite floats (above). One increment and a
    // select, nothing else: it runs once per pixel (a running total would put a
    // dependency chain through memory into that loop; locate adds the counts instead).
    void add(double value) { ++counts[counterOf(value)]; }
    // The counter that add(value) increments: 0 for the value 0, else at most 17,792, so
    // that two bytes a pixel can keep it (pass 2 of error_stats.cpp).
    static std::uint16_t counterOf(double value) { return counterOfBucket(bucketOf(value)); }
    static std::uint16_t counterOfBucket(std::uint32_t bucket) {
        return static_cast<std::uint16_t>(bucket >= firstCounted ? bucket - firstCounted + 1 : 0);
    }
    static constexpr std::uint16_t lastCounter = lastCounted - firstCounted + 1;
    static_assert(lastCounter < 0xFFFE, "two uint16 values stay free for error_stats.cpp's marks");
    // The values whose counters (counterOf) are counters[0 .. n), but for the zeros
    // (counter 0), which addZeros counts.
    void addNonzeroCounters(const std::uint16_t* counters, std::size_t n) {
        for (std::size_t j = 0; j < n; ++j) {
            if (counters[j] != 0) ++counts[counters[j]];
        }
    }
    // `count` values 0 at once: a frame's background is a long run of them, whose
    // increments of one counter would form a chain through memory.
    void addZeros(std::size_t count) { counts[0] += static_cast<std::uint32_t>(count); }
    // Every value `other` holds (the histogram of their union).
    void addCounts(const RankHistogram& other);

    // Where rank k (1-based, 1 <= k <= number of values added) lies: its bucket, and its
    // rank among that bucket's values (1-based). Throws std::out_of_range for another k.
    struct Position {
        std::uint32_t bucket = 0;
        std::size_t rankInBucket = 0;
    };
    Position locate(std::size_t k) const;

private:
    // [0]: the value 0; [1 + b - firstCounted]: bucket b. N <= Frame::maxPixels = 2^25 fits.
    std::vector<std::uint32_t> counts;
};

// The rankInBucket-th smallest of values (pass 2's collection). values is reordered.
double selectRank(std::vector<double>& values, std::size_t rankInBucket);

}  // namespace shadecheck::compare
