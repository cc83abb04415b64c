// Bucket counting and selection for RankHistogram.
#include "compare/rank_histogram.h"

#include <algorithm>
#include <stdexcept>

namespace shadecheck::compare {

namespace {
constexpr std::size_t bucketCount = std::size_t{1} << 17;  // the sign bit is always 0
}

RankHistogram::RankHistogram() : counts(bucketCount, 0) {}

RankHistogram::Position RankHistogram::locate(std::size_t k) const {
    std::size_t total = 0;
    for (std::uint32_t c : counts) total += c;
    if (k < 1 || k > total) throw std::out_of_range("RankHistogram::locate: rank out of range");
    std::size_t below = 0;
    for (std::uint32_t b = 0; b < bucketCount; ++b) {
        if (below + counts[b] >= k) return {b, k - below};
        below += counts[b];
    }
    throw std::logic_error("RankHistogram::locate: counts do not add up");
}

double selectRank(std::vector<double>& values, std::size_t rankInBucket) {
    if (rankInBucket < 1 || rankInBucket > values.size()) {
        throw std::out_of_range("selectRank: rank out of range");
    }
    auto nth = values.begin() + static_cast<std::ptrdiff_t>(rankInBucket - 1);
    std::nth_element(values.begin(), nth, values.end());
    return *nth;
}

}  // namespace shadecheck::compare
