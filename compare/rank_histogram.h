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
// select within them. Memory is 512 KiB of counts plus one bucket's values, instead of
// N doubles (66 MB for a 4K frame, which these VMs take 100+ ms to fault in). The result
// is exact: the same value a sort of all N would give.
class RankHistogram {
public:
    RankHistogram();

    // value >= 0 and finite. Inline: it runs once or twice per pixel.
    static std::uint32_t bucketOf(double value) {
        return static_cast<std::uint32_t>(std::bit_cast<std::uint64_t>(value) >> 46);
    }

    // One increment and nothing else: it runs once per pixel (a running total would put
    // a dependency chain through memory into that loop; locate adds the counts instead).
    void add(double value) { ++counts[bucketOf(value)]; }

    // Where rank k (1-based, 1 <= k <= number of values added) lies: its bucket, and its
    // rank among that bucket's values (1-based). Throws std::out_of_range for another k.
    struct Position {
        std::uint32_t bucket = 0;
        std::size_t rankInBucket = 0;
    };
    Position locate(std::size_t k) const;

private:
    std::vector<std::uint32_t> counts;  // N <= Frame::maxPixels = 2^25 fits
};

// The rankInBucket-th smallest of values (pass 2's collection). values is reordered.
double selectRank(std::vector<double>& values, std::size_t rankInBucket);

}  // namespace shadecheck::compare
