// Bucket counting and selection for RankHistogram.
#include "compare/rank_histogram.h"

#include <algorithm>
#include <stdexcept>

namespace shadecheck::compare {

namespace {
constexpr std::size_t countedBuckets = RankHistogram::lastCounted - RankHistogram::firstCounted + 1;
}

RankHistogram::RankHistogram() : counts(1 + countedBuckets, 0) {}

void RankHistogram::addCounts(const RankHistogram& other) {
    for (std::size_t b = 0; b < counts.size(); ++b) counts[b] += other.counts[b];
}

RankHistogram::Position RankHistogram::locate(std::size_t k) const {
    std::size_t total = 0;
    for (std::uint32_t c : counts) total += c;
    if (k < 1 || k > total) throw std::out_of_range("RankHistogram::locate: rank out of range");
    if (k <= counts[0]) return {bucketOf(0.0), k};
    std::size_t below = counts[0];
    for (std::size_t b = 1; b < counts.size(); ++b) {
        if (below + counts[b] >= k) return {static_cast<std::uint32_t>(firstCounted + b - 1), k - below};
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
