// Two passes over the pixels: idiff's sums, counts and maximum plus a histogram of the
// per-pixel error (pass 1), then the values of the one histogram bucket that holds the
// 99th percentile (pass 2). Both passes use every core for a large frame, and give the
// same bits on any number of threads (see measureLabelled); on one thread, pass 1 is one
// walk (sumAndTallyRun).
#include "compare/error_stats.h"

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <stdexcept>
#include <type_traits>
#include <vector>

#include "compare/pixel_buffer.h"
#include "compare/rank_histogram.h"
#include "compare/tasks.h"

namespace shadecheck::compare {

namespace {

constexpr std::size_t noPixel = static_cast<std::size_t>(-1);

// The work is cut into blocks of a fixed number of pixels, never a number derived from
// the thread count, so that what is merged, and in what order, is always the same.
constexpr std::size_t blockPixels = std::size_t{1} << 16;

// The figures that do not depend on the order in which pixels are visited, once merged
// in scan order: counts, the maximum (first in scan order among equals), the peak.
struct Tally {
    std::size_t pixels = 0;
    std::size_t nonFinite = 0;
    std::size_t firstNonFinite = noPixel;  // pixel index
    std::size_t warn = 0;
    std::size_t fail = 0;
    double maxError = -1.0;  // below any difference, so the first measured pixel sets it
    std::size_t maxPixel = 0;
    std::size_t maxChannel = 0;
    double peak = 1.0;  // max(1, largest |value|), for the PSNR

    // Adds `later`, a tally of pixels that all come after this one's in scan order. The
    // maximum moves only on a strictly larger error, so ties keep the earlier pixel.
    void merge(const Tally& later) {
        pixels += later.pixels;
        nonFinite += later.nonFinite;
        if (firstNonFinite == noPixel) firstNonFinite = later.firstNonFinite;
        warn += later.warn;
        fail += later.fail;
        if (later.maxError > maxError) {
            maxError = later.maxError;
            maxPixel = later.maxPixel;
            maxChannel = later.maxChannel;
        }
        peak = std::max(peak, later.peak);
    }

    // Adds `other`, a tally of pixels interleaved with this one's in scan order (another
    // label's): the same as merging both in scan order, ties of the maximum going to the
    // earlier pixel and the first non-finite pixel being the earlier one.
    void combine(const Tally& other) {
        pixels += other.pixels;
        nonFinite += other.nonFinite;
        firstNonFinite = std::min(firstNonFinite, other.firstNonFinite);  // noPixel is the largest
        warn += other.warn;
        fail += other.fail;
        if (other.maxError > maxError || (other.maxError == maxError && other.maxPixel < maxPixel)) {
            maxError = other.maxError;
            maxPixel = other.maxPixel;
            maxChannel = other.maxChannel;
        }
        peak = std::max(peak, other.peak);
    }
};

// The figures that do depend on the order: sums of floating-point numbers. Per channel,
// so that the additions form independent chains (a 4K frame is 25M of them); combined
// in channel order at the end.
struct Sums {
    std::vector<double> sum;
    std::vector<double> sumSquares;
    RankHistogram errors;  // of the per-pixel error e, for the percentile

    explicit Sums(std::size_t channels) : sum(channels, 0.0), sumSquares(channels, 0.0) {}
};

// idiff's rule for one channel: over the absolute threshold and over the relative one,
// relative error = d / ((|r| + |t|) / 2). d > absolute >= 0 guarantees a nonzero
// denominator, so the division only runs where it is defined; with relative = 0 the
// second test holds whenever d > 0 (d <= |r| + |t|, all finite), so it is skipped.
bool exceeds(double d, double r, double t, double absolute, double relative) {
    if (!(d > absolute)) return false;
    return relative == 0.0 || d / ((std::fabs(r) + std::fabs(t)) * 0.5) > relative;
}

// The compared planes as raw pointers, for the inner loops. Fixed > 0 makes the channel
// count a compile-time constant (the loops over channels unroll: 3 for RGB); 0 is any.
template <std::size_t Fixed>
struct Planes {
    static_assert(Fixed <= 4, "measureAny fixes 1 to 4 channels, the lanes of error_stats.cpp's Lanes");
    using Pointers = std::conditional_t<Fixed == 0, std::vector<const float*>,
                                        std::array<const float*, Fixed>>;
    Pointers reference{};
    Pointers test{};
    std::size_t channels = 0;

    explicit Planes(const ChannelPlanes& p) : channels(p.names.size()) {
        if constexpr (Fixed == 0) {
            reference.resize(channels);
            test.resize(channels);
        }
        for (std::size_t c = 0; c < channels; ++c) {
            reference[c] = p.reference[c].data();
            test[c] = p.test[c].data();
        }
    }

    std::size_t count() const { return Fixed > 0 ? Fixed : channels; }

    // Without short-circuits: one branch per pixel instead of two per channel.
    bool finite(std::size_t i) const {
        bool ok = true;
        for (std::size_t c = 0; c < count(); ++c) {
            ok &= std::isfinite(reference[c][i]) & std::isfinite(test[c][i]);
        }
        return ok;
    }

    // d = |t - r| of channel c, in double. Both values are floats, so their difference
    // is exact in double (for any exponent gap under 29 bits); every pass computes d
    // this one way, so that pass 2 finds the values pass 1 counted.
    double difference(std::size_t c, std::size_t i) const {
        return std::fabs(static_cast<double>(test[c][i]) - static_cast<double>(reference[c][i]));
    }

    // The per-pixel error e = max over channels of d.
    double pixelError(std::size_t i) const {
        double e = 0.0;
        for (std::size_t c = 0; c < count(); ++c) e = std::max(e, difference(c, i));
        return e;
    }

    // out[j] = e of pixel begin + j rounded to float, for j < n, computed in float: IEEE
    // float subtraction rounds the exact difference to nearest, and rounding to nearest
    // keeps order, so this is round(e) exactly for a finite pixel (for one with a NaN it
    // is anything, and such a pixel is never collected anyway).
    void pixelErrorsAsFloat(std::size_t begin, std::size_t n, float* out) const {
        for (std::size_t j = 0; j < n; ++j) out[j] = 0.0f;
        for (std::size_t c = 0; c < count(); ++c) {
            const float* r = reference[c] + begin;
            const float* t = test[c] + begin;
            for (std::size_t j = 0; j < n; ++j) out[j] = std::max(out[j], std::fabs(t[j] - r[j]));
        }
    }
};

// The floats that a double of one histogram bucket [lo, hi) can round to, widened to
// [largest float <= lo, smallest float >= hi]: a pixel whose float error (above) lies
// outside cannot have its exact error in the bucket, since rounding keeps order.
struct FloatRange {
    float low = 0.0f;
    float high = 0.0f;

    static FloatRange around(std::uint32_t bucket) {
        const double lo = std::bit_cast<double>(std::uint64_t{bucket} << 46);
        const double hi = std::bit_cast<double>(std::uint64_t{bucket + 1} << 46);
        constexpr double largest = std::numeric_limits<float>::max();
        constexpr float infinity = std::numeric_limits<float>::infinity();
        FloatRange range;
        // Converting a double beyond float's range is undefined, hence the tests first.
        range.low = lo >= largest ? std::numeric_limits<float>::max() : static_cast<float>(lo);
        if (static_cast<double>(range.low) > lo) range.low = std::nextafter(range.low, -infinity);
        // A thread may run with flush-to-zero on (Embree asks for it): a float difference
        // below the smallest normal float then comes out 0, where the double one does
        // not. Such a pixel's error is below that too, so only a bucket reaching below it
        // can hold it; for those, 0 is a candidate as well.
        if (lo < std::numeric_limits<float>::min()) range.low = 0.0f;
        range.high = hi > largest ? infinity : static_cast<float>(hi);
        if (static_cast<double>(range.high) < hi) range.high = std::nextafter(range.high, infinity);
        return range;
    }

    bool holds(float e) const { return e >= low && e <= high; }
};

std::optional<NonFiniteValue> nonFiniteAt(const ChannelPlanes& p, std::size_t i) {
    for (std::size_t c = 0; c < p.names.size(); ++c) {
        for (bool inReference : {true, false}) {
            float v = inReference ? p.reference[c][i] : p.test[c][i];
            if (!std::isfinite(v)) {
                int x = static_cast<int>(i % p.width);
                int y = static_cast<int>(i / p.width);
                return NonFiniteValue{x, y, p.names[c], inReference, v};
            }
        }
    }
    return std::nullopt;
}

// The plain kernels of pass 1 (the reference the tests hold the fast ones below to):
// each value tested for finiteness, each channel compared on its own.
//
// The order-dependent part of pass 1 over pixels [begin, end) of one label: sums of
// d and d^2 started from zero in scan order, then added to the label's totals, and the
// histogram. The sums live in local variables for the whole run, which the compiler
// keeps in registers (the members it cannot: they might alias), and with the channel
// count fixed the loops over channels unroll. With `overall`, the same d also continue
// the chains of every pixel's sums (a walk over all labels' runs in scan order), which
// then equal those of a walk with one label.
template <std::size_t Fixed, bool Overall>
void sumRunPlain(Sums& sums, Sums* overall, const Planes<Fixed>& p, std::size_t begin, std::size_t end) {
    using Local = std::conditional_t<Fixed == 0, std::vector<double>, std::array<double, Fixed>>;
    const std::size_t channels = p.count();
    Local sum{};
    Local sumSquares{};
    Local total{};
    Local totalSquares{};
    if constexpr (Fixed == 0) {
        sum.assign(channels, 0.0);
        sumSquares.assign(channels, 0.0);
        total.assign(channels, 0.0);
        totalSquares.assign(channels, 0.0);
    }
    if constexpr (Overall) {
        for (std::size_t c = 0; c < channels; ++c) {
            total[c] = overall->sum[c];
            totalSquares[c] = overall->sumSquares[c];
        }
    }
    std::size_t zeros = 0;  // counted here, not in the histogram (RankHistogram::addZeros)
    for (std::size_t i = begin; i < end; ++i) {
        if (!p.finite(i)) continue;
        double pixelError = 0.0;
        for (std::size_t c = 0; c < channels; ++c) {
            double d = p.difference(c, i);
            sum[c] += d;
            sumSquares[c] += d * d;
            if constexpr (Overall) {
                total[c] += d;
                totalSquares[c] += d * d;
            }
            pixelError = std::max(pixelError, d);
        }
        if (pixelError == 0.0) ++zeros;
        else sums.errors.add(pixelError);
    }
    sums.errors.addZeros(zeros);
    for (std::size_t c = 0; c < channels; ++c) {
        sums.sum[c] += sum[c];
        sums.sumSquares[c] += sumSquares[c];
        if constexpr (Overall) {
            overall->sum[c] = total[c];
            overall->sumSquares[c] = totalSquares[c];
        }
    }
}

// The order-independent part of pass 1 over pixels [begin, end) of one label. Relative
// false: both relative thresholds are 0, where exceeds(d, ...) is d > absolute, compared
// without branches. The peak is kept per channel and in float (the largest |value| of
// floats is a float), so that its maxima do not form one chain through every channel.
template <std::size_t Fixed, bool Relative>
void tallyRunPlain(Tally& tally, const Planes<Fixed>& p, const Thresholds& t, std::size_t begin,
              std::size_t end) {
    using Peaks = std::conditional_t<Fixed == 0, std::vector<float>, std::array<float, Fixed>>;
    const std::size_t channels = p.count();
    double maxError = tally.maxError;
    std::size_t maxPixel = tally.maxPixel;
    std::size_t maxChannel = tally.maxChannel;
    Peaks peak{};
    if constexpr (Fixed == 0) peak.assign(channels, 0.0f);
    std::size_t pixels = 0, warn = 0, fail = 0;
    for (std::size_t i = begin; i < end; ++i) {
        if (!p.finite(i)) {
            if (tally.nonFinite++ == 0) tally.firstNonFinite = i;
            continue;
        }
        bool warns = false;
        bool fails = false;
        for (std::size_t c = 0; c < channels; ++c) {
            const float r = p.reference[c][i];
            const float v = p.test[c][i];
            const double d = p.difference(c, i);
            if (d > maxError) {
                maxError = d;
                maxPixel = i;
                maxChannel = c;
            }
            peak[c] = std::max(peak[c], std::max(std::fabs(r), std::fabs(v)));
            if constexpr (Relative) {
                warns = warns || exceeds(d, r, v, t.warn, t.warnRelative);
                fails = fails || exceeds(d, r, v, t.fail, t.failRelative);
            } else {
                warns |= d > t.warn;
                fails |= d > t.fail;
            }
        }
        ++pixels;
        warn += warns;
        fail += fails;
    }
    tally.maxError = maxError;
    tally.maxPixel = maxPixel;
    tally.maxChannel = maxChannel;
    for (std::size_t c = 0; c < channels; ++c) {
        tally.peak = std::max(tally.peak, static_cast<double>(peak[c]));
    }
    tally.pixels += pixels;
    tally.warn += warn;
    tally.fail += fail;
}

// The fast kernels: the same figures from fewer operations per pixel. A pixel is
// finite when d_0 + ... + d_C-1 is: each d = |t - r| is >= 0, or NaN, or +inf when a
// value is not finite, and a sum of finite floats' differences stays far below double's
// range, so one test replaces 2C. The maximum and the thresholds look at e = max d: e
// exceeds a threshold when some d does, and the first channel where d = e is the one
// the plain walk, moving on a strictly larger d only, ends on.
//
// For 1 to 4 channels, a pixel's d are the lanes of one vector (Lanes): a vector's
// lanes add and multiply as scalars do, each lane's chain the scalar chain of its channel
// in the same order, so the sums are the same bits; one instruction does what one per
// channel did, and the walk's twelve chains (sums and squares, each label's and every
// pixel's) fit in four registers instead of spilling to the stack. Unused lanes hold 0.
using Lanes = double __attribute__((vector_size(4 * sizeof(double))));
using LaneBits = std::int64_t __attribute__((vector_size(4 * sizeof(double))));
constexpr std::size_t laneCount = 4;

// Fixed is 0 (any count, measureAny's default) or at most laneCount.
template <std::size_t Fixed>
using ChannelDoubles = std::conditional_t<Fixed == 0, std::vector<double>, Lanes>;

template <std::size_t Fixed>
constexpr bool inLanes = Fixed != 0;

// |x| of every lane: the sign bit cleared, as std::fabs does.
inline Lanes absolute(Lanes x) {
    constexpr std::int64_t magnitude = std::numeric_limits<std::int64_t>::max();
    return reinterpret_cast<Lanes>(reinterpret_cast<LaneBits>(x) & magnitude);
}

// e = max over the channels of d, for d >= 0 and finite (as a walk's visited pixels
// are): any order of the maxima gives the same value, and the unused lanes' 0 none.
template <std::size_t Fixed>
double largestLane(const ChannelDoubles<Fixed>& d, std::size_t channels) {
    if constexpr (inLanes<Fixed>) {
        double e = std::max(d[0], d[1]);
        return std::max(e, std::max(d[2], d[3]));
    } else {
        double e = 0.0;
        for (std::size_t c = 0; c < channels; ++c) e = std::max(e, d[c]);
        return e;
    }
}

// acc[c] += d[c] for every channel.
template <std::size_t Fixed>
void addLanes(ChannelDoubles<Fixed>& acc, const ChannelDoubles<Fixed>& d, std::size_t channels) {
    if constexpr (inLanes<Fixed>) {
        acc += d;
    } else {
        for (std::size_t c = 0; c < channels; ++c) acc[c] += d[c];
    }
}

// acc[c] += d[c] * d[c] for every channel (rounded product, then the sum: no FMA).
template <std::size_t Fixed>
void addSquares(ChannelDoubles<Fixed>& acc, const ChannelDoubles<Fixed>& d, std::size_t channels) {
    if constexpr (inLanes<Fixed>) {
        acc += d * d;
    } else {
        for (std::size_t c = 0; c < channels; ++c) acc[c] += d[c] * d[c];
    }
}

template <std::size_t Fixed>
ChannelDoubles<Fixed> zeros(std::size_t channels) {
    ChannelDoubles<Fixed> values{};
    if constexpr (Fixed == 0) values.assign(channels, 0.0);
    return values;
}

// The sums of one fast walk over a run of one label, kept in locals while it runs: the
// label's d and d^2 per channel from zero, then added to its totals (addTo); with
// Overall, every pixel's as well, continuing the chains of `overall` (see sumRunPlain).
template <std::size_t Fixed, bool Overall>
struct RunSums {
    std::size_t channels;
    ChannelDoubles<Fixed> sum = zeros<Fixed>(channels);
    ChannelDoubles<Fixed> sumSquares = zeros<Fixed>(channels);
    ChannelDoubles<Fixed> total = zeros<Fixed>(channels);
    ChannelDoubles<Fixed> totalSquares = zeros<Fixed>(channels);

    RunSums(std::size_t count, const Sums* overall) : channels(count) {
        if constexpr (Overall) {
            for (std::size_t c = 0; c < channels; ++c) {
                total[c] = overall->sum[c];
                totalSquares[c] = overall->sumSquares[c];
            }
        }
    }

    void add(const ChannelDoubles<Fixed>& d) {
        addLanes<Fixed>(sum, d, channels);
        addSquares<Fixed>(sumSquares, d, channels);
        if constexpr (Overall) {
            addLanes<Fixed>(total, d, channels);
            addSquares<Fixed>(totalSquares, d, channels);
        }
    }

    void addTo(Sums& sums, Sums* overall) const {
        for (std::size_t c = 0; c < channels; ++c) {
            sums.sum[c] += sum[c];
            sums.sumSquares[c] += sumSquares[c];
            if constexpr (Overall) {
                overall->sum[c] = total[c];
                overall->sumSquares[c] = totalSquares[c];
            }
        }
    }
};

// d of every channel of pixel i into d; returns whether the pixel is finite.
template <std::size_t Fixed>
bool differences(const Planes<Fixed>& p, std::size_t i, ChannelDoubles<Fixed>& d) {
    double total = 0.0;
    for (std::size_t c = 0; c < p.count(); ++c) {
        d[c] = p.difference(c, i);
        total += d[c];
    }
    return std::isfinite(total);
}

// d of every channel of pixel i into d, for a pixel known to be finite.
template <std::size_t Fixed>
void differencesOf(const Planes<Fixed>& p, std::size_t i, ChannelDoubles<Fixed>& d) {
    if constexpr (inLanes<Fixed>) {
        Lanes r{}, t{};
        for (std::size_t c = 0; c < Fixed; ++c) {
            r[c] = p.reference[c][i];
            t[c] = p.test[c][i];
        }
        d = absolute(t - r);  // Planes::difference, lane by lane
    } else {
        for (std::size_t c = 0; c < p.count(); ++c) d[c] = p.difference(c, i);
    }
}

template <std::size_t Fixed, bool Overall>
void sumRun(Sums& sums, Sums* overall, const Planes<Fixed>& p, std::size_t begin, std::size_t end) {
    const std::size_t channels = p.count();
    ChannelDoubles<Fixed> d = zeros<Fixed>(channels);
    RunSums<Fixed, Overall> run(channels, overall);
    std::size_t zeroErrors = 0;  // counted here, not in the histogram (RankHistogram::addZeros)
    for (std::size_t i = begin; i < end; ++i) {
        if (!differences(p, i, d)) continue;
        run.add(d);
        const double pixelError = largestLane<Fixed>(d, channels);
        if (pixelError == 0.0) ++zeroErrors;
        else sums.errors.add(pixelError);
    }
    sums.errors.addZeros(zeroErrors);
    run.addTo(sums, overall);
}

// What a walk adds to a Tally, kept in locals while it runs (tallyRun, sumAndTallyRun):
// the largest difference and where it is, each channel's peak value, the counts over
// the thresholds.
template <std::size_t Fixed, bool Relative>
struct RunTally {
    using Peaks = std::conditional_t<Fixed == 0, std::vector<float>, std::array<float, Fixed>>;

    RunTally(const Tally& tally, std::size_t channels)
        : maxError(tally.maxError), maxPixel(tally.maxPixel), maxChannel(tally.maxChannel) {
        if constexpr (Fixed == 0) peak.assign(channels, 0.0f);
    }

    void peakOf(const Planes<Fixed>& p, std::size_t c, std::size_t i) {
        peak[c] = std::max(peak[c], std::max(std::fabs(p.reference[c][i]), std::fabs(p.test[c][i])));
    }

    // The largest of `largest` and channel c's |value| bit patterns over pixels [begin, end).
    static std::uint32_t largestMagnitudeBits(const Planes<Fixed>& p, std::size_t c, std::size_t begin,
                                              std::size_t end, std::uint32_t largest) {
        const float* r = p.reference[c];
        const float* v = p.test[c];
        for (std::size_t i = begin; i < end; ++i) {
            const std::uint32_t a = std::bit_cast<std::uint32_t>(r[i]) & 0x7fffffffu;
            const std::uint32_t b = std::bit_cast<std::uint32_t>(v[i]) & 0x7fffffffu;
            largest = std::max(largest, std::max(a, b));
        }
        return largest;
    }

    // The peaks of pixels [begin, end), outside the walk's loop, which then carries twelve
    // operations a pixel fewer. allFinite: no pixel there was left out, so each channel's
    // largest |value| is taken as an integer maximum of the bit patterns with the sign
    // cleared (for floats >= 0 these order as the values do, and +0 is the only zero
    // left), a loop the compiler vectorizes; else pixel by pixel, the finite ones only.
    void peaksOf(const Planes<Fixed>& p, std::size_t begin, std::size_t end, bool allFinite) {
        for (std::size_t c = 0; c < p.count(); ++c) {
            if (!allFinite) {
                for (std::size_t i = begin; i < end; ++i) {
                    if (p.finite(i)) peakOf(p, c, i);
                }
                continue;
            }
            const std::uint32_t largest = largestMagnitudeBits(p, c, begin, end, std::bit_cast<std::uint32_t>(peak[c]));
            peak[c] = std::bit_cast<float>(largest);
        }
    }

    // The same for a chunk whose values are all finite, which it then says: true when each
    // channel's largest pattern is below the exponent's all-ones (0x7f800000, infinity and
    // NaN), the peaks then taken; false, and nothing taken, otherwise.
    bool peaksIfFinite(const Planes<Fixed>& p, std::size_t begin, std::size_t end) {
        Peaks found = peak;
        for (std::size_t c = 0; c < p.count(); ++c) {
            const std::uint32_t largest = largestMagnitudeBits(p, c, begin, end, std::bit_cast<std::uint32_t>(peak[c]));
            if (largest >= 0x7f800000u) return false;
            found[c] = std::bit_cast<float>(largest);
        }
        peak = found;
        return true;
    }

    // Pixel i, finite, whose channels differ by d, the largest by e.
    void judge(const Planes<Fixed>& p, const Thresholds& t, const ChannelDoubles<Fixed>& d, double e, std::size_t i) {
        if (e > maxError) {
            maxError = e;
            maxPixel = i;
            maxChannel = 0;
            while (d[maxChannel] != e) ++maxChannel;
        }
        bool warns = false;
        bool fails = false;
        if constexpr (Relative) {
            for (std::size_t c = 0; c < p.count(); ++c) {
                const float r = p.reference[c][i];
                const float v = p.test[c][i];
                warns = warns || exceeds(d[c], r, v, t.warn, t.warnRelative);
                fails = fails || exceeds(d[c], r, v, t.fail, t.failRelative);
            }
        } else {
            warns = e > t.warn;
            fails = e > t.fail;
        }
        ++pixels;
        warn += warns;
        fail += fails;
    }

    void addTo(Tally& tally) const {
        tally.maxError = maxError;
        tally.maxPixel = maxPixel;
        tally.maxChannel = maxChannel;
        for (const float channelPeak : peak) tally.peak = std::max(tally.peak, static_cast<double>(channelPeak));
        tally.pixels += pixels;
        tally.warn += warn;
        tally.fail += fail;
    }

    double maxError;
    std::size_t maxPixel;
    std::size_t maxChannel;
    Peaks peak{};
    std::size_t pixels = 0, warn = 0, fail = 0;
};

// Pixels per chunk of the fast walks: 512 pixels of 3 channel pairs are 12 KiB, which
// stay in the level-1 cache for their peaks.
constexpr std::size_t peakChunk = 512;

// Calls visit(i), with d holding pixel i's differences, for each finite pixel of [begin,
// end) in scan order, counting the others in the tally and calling skip(i) for them. In
// chunks, each one's peaks taken first (RunTally::peaksIfFinite), which tells whether
// its pixels need the finiteness test; a chunk that does not goes to visitFinite(chunk,
// stop) whole (the overload below: visit for each pixel).
template <std::size_t Fixed, bool Relative, typename Visit, typename Skip, typename VisitFinite>
void walkFinite(RunTally<Fixed, Relative>& run, Tally& tally, const Planes<Fixed>& p, ChannelDoubles<Fixed>& d,
                std::size_t begin, std::size_t end, Visit visit, Skip skip, VisitFinite visitFinite) {
    for (std::size_t chunk = begin; chunk < end; chunk += peakChunk) {
        const std::size_t stop = std::min(end, chunk + peakChunk);
        if (run.peaksIfFinite(p, chunk, stop)) {
            visitFinite(chunk, stop);
            continue;
        }
        for (std::size_t i = chunk; i < stop; ++i) {
            if (!differences(p, i, d)) {
                if (tally.nonFinite++ == 0) tally.firstNonFinite = i;
                skip(i);
                continue;
            }
            visit(i);
        }
        run.peaksOf(p, chunk, stop, false);
    }
}

template <std::size_t Fixed, bool Relative, typename Visit, typename Skip>
void walkFinite(RunTally<Fixed, Relative>& run, Tally& tally, const Planes<Fixed>& p, ChannelDoubles<Fixed>& d,
                std::size_t begin, std::size_t end, Visit visit, Skip skip) {
    walkFinite(run, tally, p, d, begin, end, visit, skip, [&](std::size_t chunk, std::size_t stop) {
        for (std::size_t i = chunk; i < stop; ++i) {
            differencesOf(p, i, d);
            visit(i);
        }
    });
}

template <std::size_t Fixed, bool Relative>
void tallyRun(Tally& tally, const Planes<Fixed>& p, const Thresholds& t, std::size_t begin, std::size_t end) {
    const std::size_t channels = p.count();
    ChannelDoubles<Fixed> d = zeros<Fixed>(channels);
    RunTally<Fixed, Relative> run(tally, channels);
    auto judge = [&](std::size_t i) { run.judge(p, t, d, largestLane<Fixed>(d, channels), i); };
    walkFinite(run, tally, p, d, begin, end, judge, [](std::size_t) {});
    run.addTo(tally);
}

// A chunk of finite pixels (at most peakChunk) in planes of its own: each channel's d
// and the pixel's e, for the loops over the chunk that need no order (counts, maximum,
// histogram counters), which vectorize across pixels; the sums take d as lanes.
template <std::size_t Fixed>
struct ChunkTile {
    static constexpr std::size_t channels = Fixed;  // 1 to laneCount
    alignas(32) std::array<std::array<double, peakChunk>, channels> d;
    alignas(32) std::array<double, peakChunk> e;
    std::array<std::uint16_t, peakChunk> counter;

    void fill(const Planes<Fixed>& p, std::size_t begin, std::size_t n) {
        for (std::size_t c = 0; c < channels; ++c) {
            double* out = d[c].data();
            for (std::size_t j = 0; j < n; ++j) out[j] = p.difference(c, begin + j);
        }
        double* largest = e.data();
        for (std::size_t j = 0; j < n; ++j) largest[j] = d[0][j];
        for (std::size_t c = 1; c < channels; ++c) {
            const double* dc = d[c].data();
            for (std::size_t j = 0; j < n; ++j) largest[j] = std::max(largest[j], dc[j]);
        }
    }

    // Whether pixels [begin, begin + n) hold the same bits in both frames, every channel:
    // then every d is 0, for finite values (the caller knows them finite). An OR of XORs,
    // a loop the compiler vectorizes.
    static bool same(const Planes<Fixed>& p, std::size_t begin, std::size_t n) {
        std::uint32_t differ = 0;
        for (std::size_t c = 0; c < channels; ++c) {
            const float* r = p.reference[c] + begin;
            const float* t = p.test[c] + begin;
            for (std::size_t j = 0; j < n; ++j) {
                differ |= std::bit_cast<std::uint32_t>(r[j]) ^ std::bit_cast<std::uint32_t>(t[j]);
            }
        }
        return differ == 0;
    }

    // Pixel j's d as lanes (differencesOf's).
    Lanes lanes(std::size_t j) const {
        Lanes x{};
        for (std::size_t c = 0; c < channels; ++c) x[c] = d[c][j];
        return x;
    }

    // out[j] = RankHistogram::counterOf(e[j]); returns how many are 0 (e = 0).
    std::size_t countersInto(std::size_t n, std::uint16_t* out) const {
        std::size_t zeros = 0;
        for (std::size_t j = 0; j < n; ++j) {
            out[j] = RankHistogram::counterOf(e[j]);
            zeros += e[j] == 0.0;
        }
        return zeros;
    }

    // RunTally::judge of every pixel, absolute thresholds: the counts, and the maximum
    // moved only by a strictly larger e, to the first pixel and channel holding it.
    template <bool Relative>
    void judge(RunTally<Fixed, Relative>& run, const Thresholds& t, std::size_t begin, std::size_t n) const {
        std::size_t warn = 0, fail = 0;
        for (std::size_t j = 0; j < n; ++j) {
            warn += e[j] > t.warn;
            fail += e[j] > t.fail;
        }
        // The maximum four pixels at a time: e holds no NaN, so any order of the maxima
        // gives the same value (a loop of std::max the compiler keeps in order).
        Lanes four = {-1.0, -1.0, -1.0, -1.0};
        std::size_t j = 0;
        for (; j + laneCount <= n; j += laneCount) {
            Lanes x;
            std::memcpy(&x, e.data() + j, sizeof x);
            four = four < x ? x : four;
        }
        double largest = std::max(std::max(four[0], four[1]), std::max(four[2], four[3]));
        for (; j < n; ++j) largest = std::max(largest, e[j]);
        run.pixels += n;
        run.warn += warn;
        run.fail += fail;
        if (!(largest > run.maxError)) return;
        j = 0;
        while (e[j] != largest) ++j;
        run.maxError = largest;
        run.maxPixel = begin + j;
        run.maxChannel = 0;
        while (d[run.maxChannel][j] != largest) ++run.maxChannel;
    }
};

// Pass 2's shortcut after a walk on one thread (measureLabelled's keepCounters): each
// pixel's histogram counter (RankHistogram::counterOf its e), two bytes a pixel, so that
// pass 2 finds the pixels of rank k's bucket by one comparison each instead of reading
// every compared plane again. notCounted marks a pixel left out (not finite); noCounter
// is written nowhere, the target of a slot that collects nothing.
constexpr std::uint16_t notCounted = 0xFFFF;
constexpr std::uint16_t noCounter = 0xFFFE;

// sumRun and tallyRun in one walk, each pixel's d computed once: what one thread runs
// (the tally of one walk in scan order is the merge of its blocks' tallies); with
// counters, each pixel's histogram counter kept there.
template <std::size_t Fixed, bool Overall, bool Relative>
void sumAndTallyRun(Sums& sums, Sums* overall, Tally& tally, const Planes<Fixed>& p, const Thresholds& t,
                    std::size_t begin, std::size_t end, std::uint16_t* counters) {
    const std::size_t channels = p.count();
    ChannelDoubles<Fixed> d = zeros<Fixed>(channels);
    RunSums<Fixed, Overall> runSums(channels, overall);
    RunTally<Fixed, Relative> run(tally, channels);
    std::size_t zeroErrors = 0;
    // A chunk of finite pixels with absolute thresholds, the figures of each kind taken
    // over the whole chunk (ChunkTile): the sums' chains pixel by pixel in scan order, the
    // rest in loops the compiler vectorizes.
    auto addChunk = [&](std::size_t chunk, std::size_t stop) {
        if constexpr (inLanes<Fixed>) {
            const std::size_t n = stop - chunk;
            if (ChunkTile<Fixed>::same(p, chunk, n)) {
                // Every e is 0: counter 0, no sum changes (below), no threshold exceeded, and
                // the maximum moves (to the chunk's first pixel and channel) only from none.
                if (counters != nullptr) std::fill(counters + chunk, counters + stop, std::uint16_t{0});
                zeroErrors += n;
                run.pixels += n;
                if (0.0 > run.maxError) {
                    run.maxError = 0.0;
                    run.maxPixel = chunk;
                    run.maxChannel = 0;
                }
                return;
            }
            ChunkTile<Fixed> tile;  // on the stack, left unwritten until fill
            tile.fill(p, chunk, n);
            std::uint16_t* kept = counters != nullptr ? counters + chunk : tile.counter.data();
            const std::size_t zeros = tile.countersInto(n, kept);
            // A chunk whose every d is 0 though not the same bits (-0 against +0) adds +0
            // to sums that are >= +0, which leaves their bits as they are, and no nonzero
            // counter: its chains and its histogram loop are skipped.
            if (zeros < n) {
                for (std::size_t j = 0; j < n; ++j) runSums.add(tile.lanes(j));
                sums.errors.addNonzeroCounters(kept, n);
            }
            zeroErrors += zeros;
            tile.judge(run, t, chunk, n);
        }
    };
    // The sums' chains go on through walkFinite's chunks in scan order.
    auto add = [&](std::size_t i) {
        runSums.add(d);
        const double e = largestLane<Fixed>(d, channels);
        if (e == 0.0) ++zeroErrors;
        else sums.errors.add(e);
        if (counters != nullptr) counters[i] = RankHistogram::counterOf(e);
        run.judge(p, t, d, e, i);
    };
    auto skip = [counters](std::size_t i) {
        if (counters != nullptr) counters[i] = notCounted;
    };
    if constexpr (inLanes<Fixed> && !Relative) walkFinite(run, tally, p, d, begin, end, add, skip, addChunk);
    else walkFinite(run, tally, p, d, begin, end, add, skip);
    sums.errors.addZeros(zeroErrors);
    runSums.addTo(sums, overall);
    run.addTo(tally);
}

// The label of pixels no statistic covers (measureClass's other classes).
constexpr std::size_t unmeasured = static_cast<std::size_t>(-1);

// Calls run(label, begin, end) for each maximal stretch of pixels in [begin, end) with
// the same label (a whole frame, or a row's stretch of a class), in scan order, except
// the stretches labelled unmeasured.
// A LabelOf with a runEnd(begin, end) finds where a run ends its own way (below); any
// other is asked pixel by pixel (the plain scan).
template <typename LabelOf, typename Run>
void forEachRun(std::size_t begin, std::size_t end, LabelOf labelOf, Run run) {
    while (begin < end) {
        std::size_t label = labelOf(begin);
        std::size_t stop = begin + 1;
        if constexpr (requires { labelOf.runEnd(begin, end); }) {
            stop = labelOf.runEnd(begin, end);
        } else {
            while (stop < end && labelOf(stop) == label) ++stop;
        }
        if (label != unmeasured) run(label, begin, stop);
        begin = stop;
    }
}

// The first i in [begin, end) where (bytes[i] == v) != Equal, else end: eight bytes at a
// time, w ^ (v in every byte) having a zero byte exactly where a byte equals v. The
// lowest zero byte of x is the lowest set 0x80 of (x - 0x01..01) & ~x & 0x80..80 (the
// borrow can only make bytes above it look zero), and little-endian loads put it first.
template <bool Equal>
std::size_t runOfBytes(const std::uint8_t* bytes, std::size_t begin, std::size_t end, std::uint8_t v) {
    if constexpr (std::endian::native == std::endian::little) {
        constexpr std::uint64_t ones = 0x0101010101010101u;
        const std::uint64_t pattern = ones * v;
        for (; begin + 8 <= end; begin += 8) {
            std::uint64_t w;
            std::memcpy(&w, bytes + begin, sizeof w);
            const std::uint64_t x = w ^ pattern;
            const std::uint64_t stops = Equal ? x : (x - ones) & ~x & (ones << 7);  // Equal: a differing byte
            if (stops != 0) return begin + static_cast<std::size_t>(std::countr_zero(stops)) / 8;
        }
    }
    while (begin < end && (bytes[begin] == v) == Equal) ++begin;
    return begin;
}

// The labels of the fast statistics, each with its runEnd: the maximal run of one label
// that starts at `begin`, the same runs as the plain scan's (runOfBytes over the classes).
struct EveryPixel {
    std::size_t operator()(std::size_t) const { return 0; }
    std::size_t runEnd(std::size_t, std::size_t end) const { return end; }
};

struct ByClass {
    std::span<const PixelClass> classes;
    std::size_t operator()(std::size_t i) const { return static_cast<std::size_t>(classes[i]); }
    std::size_t runEnd(std::size_t begin, std::size_t end) const {
        const auto* bytes = reinterpret_cast<const std::uint8_t*>(classes.data());
        return runOfBytes<true>(bytes, begin + 1, end, bytes[begin]);
    }
};

// Label 0 for the class `only`, unmeasured for every other.
struct OnlyClass {
    std::span<const PixelClass> classes;
    PixelClass only;
    std::size_t operator()(std::size_t i) const { return classes[i] == only ? std::size_t{0} : unmeasured; }
    std::size_t runEnd(std::size_t begin, std::size_t end) const {
        const auto* bytes = reinterpret_cast<const std::uint8_t*>(classes.data());
        const auto v = static_cast<std::uint8_t>(only);
        return bytes[begin] == v ? runOfBytes<true>(bytes, begin + 1, end, v) : runOfBytes<false>(bytes, begin + 1, end, v);
    }
};

ErrorStats finish(const Tally& tally, const Sums& sums, const ChannelPlanes& p) {
    ErrorStats s;
    s.pixels = tally.pixels;
    s.nonFinitePixels = tally.nonFinite;
    if (tally.firstNonFinite != noPixel) s.firstNonFinite = nonFiniteAt(p, tally.firstNonFinite);
    s.warnPixels = tally.warn;
    s.failPixels = tally.fail;
    if (tally.pixels == 0) return s;
    double sum = 0.0;
    double sumSquares = 0.0;
    for (std::size_t c = 0; c < sums.sum.size(); ++c) {
        sum += sums.sum[c];
        sumSquares += sums.sumSquares[c];
    }
    double values = static_cast<double>(tally.pixels) * static_cast<double>(p.names.size());
    s.mean = sum / values;
    s.rms = std::sqrt(sumSquares / values);
    s.peak = tally.peak;
    s.psnr = *s.rms > 0.0 ? 20.0 * std::log10(tally.peak / *s.rms)
                          : std::numeric_limits<double>::infinity();
    s.warnPercent = 100.0 * static_cast<double>(tally.warn) / static_cast<double>(tally.pixels);
    s.failPercent = 100.0 * static_cast<double>(tally.fail) / static_cast<double>(tally.pixels);
    MaxError m;
    m.error = tally.maxError;
    m.x = static_cast<int>(tally.maxPixel % p.width);
    m.y = static_cast<int>(tally.maxPixel / p.width);
    m.channel = p.names[tally.maxChannel];
    for (std::size_t c = 0; c < p.names.size(); ++c) {
        m.reference.push_back(p.reference[c][tally.maxPixel]);
        m.test.push_back(p.test[c][tally.maxPixel]);
    }
    s.max = std::move(m);
    return s;
}

// Statistics of the pixels grouped by labelOf(i) in [0, labels), and with `overall`
// (where no pixel is unmeasured) of every pixel as well, in the same passes: entry
// `labels` of the result, the figures measure() gives, bit for bit.
//
// Why the result is the same on any number of threads: pass 1 is split by the kind of
// figure. The sums are floating-point additions, whose result depends on their order,
// so they (and the histogram, to balance the work) stay one walk over the frame in scan
// order: task 0, exactly what a single thread computes. Everything else (the Tally) is
// computed per block of blockPixels pixels, the blocks being tasks 1.. on whatever
// thread is free, and merged in block order, which makes it independent of who
// computed what. Pass 2 collects each block's bucket values separately and joins them
// in block order; the selected rank does not depend on that order anyway.
template <std::size_t Fixed, typename LabelOf>
std::vector<ErrorStats> measureLabelled(const ChannelPlanes& named, const Thresholds& t, std::size_t labels,
                                        LabelOf labelOf, unsigned askedThreads, bool overall, bool plain,
                                        bool keepCounters) {
    const Planes<Fixed> p(named);
    const std::size_t n = static_cast<std::size_t>(named.width) * named.height;
    const std::size_t blocks = (n + blockPixels - 1) / blockPixels;
    const unsigned threads = threadsFor(n, askedThreads);
    auto blockBegin = [n](std::size_t b) { return std::min(n, b * blockPixels); };
    const std::size_t slots = labels + (overall ? 1 : 0);  // the labels, then every pixel

    const bool relative = t.warnRelative != 0.0 || t.failRelative != 0.0;
    std::vector<Sums> sums;  // each made in place: a histogram is 71 KiB to copy
    sums.reserve(slots);
    for (std::size_t l = 0; l < slots; ++l) sums.emplace_back(named.names.size());
    std::vector<Tally> tally(slots);
    const bool oneWalk = threads == 1 && !plain;
    // Written where pass 1 measures, read only there: left unwritten elsewhere (PixelBuffer).
    PixelBuffer<std::uint16_t> counters(oneWalk && keepCounters ? n : 0);
    if (oneWalk) {
        // One thread: one walk for both parts of pass 1.
        std::uint16_t* kept = counters.empty() ? nullptr : counters.data();
        forEachRun(0, n, labelOf, [&](std::size_t label, std::size_t begin, std::size_t end) {
            Sums* every = overall ? &sums[labels] : nullptr;
            Sums& mine = sums[label];
            if (overall && relative) sumAndTallyRun<Fixed, true, true>(mine, every, tally[label], p, t, begin, end, kept);
            else if (overall) sumAndTallyRun<Fixed, true, false>(mine, every, tally[label], p, t, begin, end, kept);
            else if (relative) sumAndTallyRun<Fixed, false, true>(mine, every, tally[label], p, t, begin, end, kept);
            else sumAndTallyRun<Fixed, false, false>(mine, every, tally[label], p, t, begin, end, kept);
        });
    }
    const std::size_t tallyBlocks = oneWalk ? 0 : blocks;
    std::vector<Tally> blockTallies(tallyBlocks * labels);  // [block * labels + label]
    if (tallyBlocks > 0) runTasks(1 + blocks, threads, [&](std::size_t task) {
        if (task == 0) {
            forEachRun(0, n, labelOf, [&](std::size_t label, std::size_t begin, std::size_t end) {
                if (plain && overall) sumRunPlain<Fixed, true>(sums[label], &sums[labels], p, begin, end);
                else if (plain) sumRunPlain<Fixed, false>(sums[label], nullptr, p, begin, end);
                else if (overall) sumRun<Fixed, true>(sums[label], &sums[labels], p, begin, end);
                else sumRun<Fixed, false>(sums[label], nullptr, p, begin, end);
            });
            return;
        }
        const std::size_t b = task - 1;
        Tally* tallies = &blockTallies[b * labels];
        forEachRun(blockBegin(b), blockBegin(b + 1), labelOf,
                   [&](std::size_t label, std::size_t begin, std::size_t end) {
                       if (plain && relative) tallyRunPlain<Fixed, true>(tallies[label], p, t, begin, end);
                       else if (plain) tallyRunPlain<Fixed, false>(tallies[label], p, t, begin, end);
                       else if (relative) tallyRun<Fixed, true>(tallies[label], p, t, begin, end);
                       else tallyRun<Fixed, false>(tallies[label], p, t, begin, end);
                   });
    });
    for (std::size_t b = 0; b < tallyBlocks; ++b) {
        for (std::size_t l = 0; l < labels; ++l) tally[l].merge(blockTallies[b * labels + l]);
    }
    if (overall) {
        // Counts are integers: every pixel's histogram is the labels' histograms added.
        for (std::size_t l = 0; l < labels; ++l) {
            tally[labels].combine(tally[l]);
            sums[labels].errors.addCounts(sums[l].errors);
        }
    }

    // p99 by nearest rank, k = ceil(0.99 N) = (99 N + 99) / 100 in integers: pass 2
    // collects the values of each slot's bucket holding rank k. Bucket 0 holds only
    // e = 0 (a nonzero difference of two floats is at least 2^-149, whose bucket is far
    // above 0), so when rank k lies there, as for identical frames, p99 is 0 without a
    // pass 2, which would otherwise collect every pixel of the frame.
    std::vector<RankHistogram::Position> where(slots);
    std::vector<std::uint8_t> collect(slots, 0);  // bytes, not bits: read once or twice per pixel in pass 2
    bool any = false;
    for (std::size_t l = 0; l < slots; ++l) {
        if (tally[l].pixels == 0) continue;
        where[l] = sums[l].errors.locate((99 * tally[l].pixels + 99) / 100);
        collect[l] = where[l].bucket != RankHistogram::bucketOf(0.0);
        any = any || collect[l];
    }
    std::vector<std::vector<double>> blockValues(any ? blocks * slots : 0);
    if (any) {
        std::vector<FloatRange> candidates(slots);
        for (std::size_t l = 0; l < slots; ++l) {
            if (collect[l]) candidates[l] = FloatRange::around(where[l].bucket);
        }
        // Fast: run by run (the runs of labels that nothing collects skipped), tiles of
        // float errors, then per pixel one test of the run's label's range and every
        // pixel's, a slot that collects nothing having the empty range [+inf, -inf];
        // the exact test (as the plain pass's below) only for the few that pass.
        constexpr float infinity = std::numeric_limits<float>::infinity();
        std::vector<float> lows(labels, infinity), highs(labels, -infinity);
        for (std::size_t l = 0; l < labels; ++l) {
            if (collect[l]) lows[l] = candidates[l].low, highs[l] = candidates[l].high;
        }
        const bool everyCollects = overall && collect[labels];
        const float everyLow = everyCollects ? candidates[labels].low : infinity;
        const float everyHigh = everyCollects ? candidates[labels].high : -infinity;
        if (!counters.empty()) {
            // With the counters kept: a pixel is in rank k's bucket exactly when its
            // counter is that bucket's, found sixteen at a time; e only for those.
            std::vector<std::uint16_t> targets(labels, noCounter);
            for (std::size_t l = 0; l < labels; ++l) {
                if (collect[l]) targets[l] = RankHistogram::counterOfBucket(where[l].bucket);
            }
            const std::uint16_t everyTarget =
                everyCollects ? RankHistogram::counterOfBucket(where[labels].bucket) : noCounter;
            const std::uint16_t* kept = counters.data();
            for (std::size_t b = 0; b < blocks; ++b) {
                forEachRun(blockBegin(b), blockBegin(b + 1), labelOf, [&](std::size_t l, std::size_t begin, std::size_t end) {
                    const std::uint16_t mine = targets[l];
                    if (mine == noCounter && everyTarget == noCounter) return;  // no slot of these pixels collects
                    constexpr std::size_t tile = 256;
                    for (std::size_t t0 = begin; t0 < end; t0 += tile) {
                        const std::size_t stop = std::min(end, t0 + tile);
                        std::uint32_t found = 0;
                        for (std::size_t i = t0; i < stop; ++i) found += (kept[i] == mine) | (kept[i] == everyTarget);
                        if (found == 0) continue;
                        for (std::size_t i = t0; i < stop; ++i) {
                            const bool inMine = kept[i] == mine, inEvery = kept[i] == everyTarget;
                            if (!(inMine | inEvery)) continue;
                            const double e = p.pixelError(i);
                            if (inMine) blockValues[b * slots + l].push_back(e);
                            if (inEvery) blockValues[b * slots + labels].push_back(e);
                        }
                    }
                });
            }
        } else if (!plain) runTasks(blocks, threads, [&](std::size_t b) {
            constexpr std::size_t tile = 256;
            std::array<float, tile> errorF;
            auto keep = [&](std::size_t slot, double e) {
                if (RankHistogram::bucketOf(e) == where[slot].bucket) blockValues[b * slots + slot].push_back(e);
            };
            forEachRun(blockBegin(b), blockBegin(b + 1), labelOf, [&](std::size_t l, std::size_t begin, std::size_t end) {
                const float low = lows[l], high = highs[l];
                if (!(low <= high) && !(everyLow <= everyHigh)) return;  // no slot of these pixels collects
                for (std::size_t t0 = begin; t0 < end; t0 += tile) {
                    const std::size_t count = std::min(tile, end - t0);
                    p.pixelErrorsAsFloat(t0, count, errorF.data());
                    // Most tiles hold no candidate: a vectorized test of the whole tile first.
                    std::uint32_t candidates = 0;
                    for (std::size_t j = 0; j < count; ++j) {
                        const float eF = errorF[j];
                        const bool candidate = ((eF >= low) & (eF <= high)) | ((eF >= everyLow) & (eF <= everyHigh));
                        candidates += candidate ? 1u : 0u;
                    }
                    if (candidates == 0) continue;
                    for (std::size_t j = 0; j < count; ++j) {
                        const float eF = errorF[j];
                        const bool mine = (eF >= low) & (eF <= high);
                        const bool every = (eF >= everyLow) & (eF <= everyHigh);
                        if (!(mine | every)) [[likely]] continue;
                        if (!p.finite(t0 + j)) continue;
                        const double e = p.pixelError(t0 + j);
                        if (mine) keep(l, e);
                        if (every) keep(labels, e);
                    }
                }
            });
        });
        else runTasks(blocks, threads, [&](std::size_t b) {
            // Tiles of float errors first, a loop the compiler vectorizes; then the exact
            // test, only for the pixels whose float error says they may be in the bucket.
            constexpr std::size_t tile = 256;
            std::array<float, tile> errorF;
            auto offer = [&](std::size_t slot, std::size_t i, float eF, std::optional<double>& e) {
                if (!collect[slot] || !candidates[slot].holds(eF)) return;
                if (!e) {
                    if (!p.finite(i)) return;
                    e = p.pixelError(i);
                }
                if (RankHistogram::bucketOf(*e) == where[slot].bucket) blockValues[b * slots + slot].push_back(*e);
            };
            // Run by run, so that the pixels no slot measures are not looked at.
            forEachRun(blockBegin(b), blockBegin(b + 1), labelOf, [&](std::size_t l, std::size_t begin, std::size_t end) {
                if (!collect[l] && !(overall && collect[labels])) return;
                for (std::size_t t0 = begin; t0 < end; t0 += tile) {
                    const std::size_t count = std::min(tile, end - t0);
                    p.pixelErrorsAsFloat(t0, count, errorF.data());
                    for (std::size_t j = 0; j < count; ++j) {
                        std::optional<double> e;  // computed once, for the first slot that may want it
                        offer(l, t0 + j, errorF[j], e);
                        if (overall) offer(labels, t0 + j, errorF[j], e);
                    }
                }
            });
        });
    }
    std::vector<ErrorStats> stats;
    for (std::size_t l = 0; l < slots; ++l) {
        stats.push_back(finish(tally[l], sums[l], named));
        if (tally[l].pixels == 0) continue;
        if (!collect[l]) {
            stats.back().p99 = 0.0;
            continue;
        }
        std::vector<double> bucket;
        for (std::size_t b = 0; b < blocks; ++b) {
            const std::vector<double>& values = blockValues[b * slots + l];
            bucket.insert(bucket.end(), values.begin(), values.end());
        }
        stats.back().p99 = selectRank(bucket, where[l].rankInBucket);
    }
    return stats;
}

// measureLabelled with the channel count fixed at compile time for 1 to 4 channels.
template <typename LabelOf>
std::vector<ErrorStats> measureAny(const ChannelPlanes& named, const Thresholds& t, std::size_t labels,
                                   LabelOf labelOf, unsigned threads, bool overall = false, bool plain = false,
                                   bool keepCounters = false) {
    switch (named.names.size()) {
    case 1: return measureLabelled<1>(named, t, labels, labelOf, threads, overall, plain, keepCounters);
    case 2: return measureLabelled<2>(named, t, labels, labelOf, threads, overall, plain, keepCounters);
    case 3: return measureLabelled<3>(named, t, labels, labelOf, threads, overall, plain, keepCounters);
    case 4: return measureLabelled<4>(named, t, labels, labelOf, threads, overall, plain, keepCounters);
    default: return measureLabelled<0>(named, t, labels, labelOf, threads, overall, plain, keepCounters);
    }
}

}  // namespace

std::ostream& operator<<(std::ostream& out, const ErrorStats& s) {
    auto show = [&out](const char* name, const std::optional<double>& v) {
        out << ' ' << name << ' ';
        if (v) out << *v;
        else out << "n/a";
    };
    out << "ErrorStats{pixels " << s.pixels << " nonfinite " << s.nonFinitePixels;
    show("mean", s.mean);
    show("rms", s.rms);
    show("psnr", s.psnr);
    show("p99", s.p99);
    if (s.max) {
        out << " max " << s.max->error << " @ (" << s.max->x << ", " << s.max->y << ", "
            << s.max->channel << ")";
    }
    out << " warn " << s.warnPixels << " fail " << s.failPixels << '}';
    return out;
}

ChannelPlanes planesOf(const image::Frame& reference, const image::Frame& test,
                       const std::vector<std::string>& names) {
    if (reference.width() != test.width() || reference.height() != test.height()) {
        throw std::invalid_argument("planesOf: frames differ in size");
    }
    ChannelPlanes p;
    p.width = reference.width();
    p.height = reference.height();
    p.names = names;
    for (const std::string& name : names) {
        p.reference.push_back(reference.channel(name));
        p.test.push_back(test.channel(name));
    }
    return p;
}

ErrorStats measure(const ChannelPlanes& planes, const Thresholds& thresholds, unsigned threads) {
    return measureAny(planes, thresholds, 1, EveryPixel{}, threads)[0];
}

std::array<ErrorStats, pixelClassCount> measureByClass(const ChannelPlanes& planes,
                                                       const Thresholds& thresholds,
                                                       std::span<const PixelClass> classes,
                                                       unsigned threads) {
    std::size_t n = static_cast<std::size_t>(planes.width) * planes.height;
    if (classes.size() != n) {
        throw std::invalid_argument("measureByClass: one class per pixel expected");
    }
    std::vector<ErrorStats> stats = measureAny(planes, thresholds, pixelClassCount, ByClass{classes}, threads);
    std::array<ErrorStats, pixelClassCount> result;
    std::move(stats.begin(), stats.end(), result.begin());
    return result;
}

ErrorStats measurePlain(const ChannelPlanes& planes, const Thresholds& thresholds, unsigned threads) {
    constexpr bool overall = false, plain = true;
    return measureAny(planes, thresholds, 1, [](std::size_t) { return std::size_t{0}; }, threads, overall, plain)[0];
}

std::array<ErrorStats, pixelClassCount> measureByClassPlain(const ChannelPlanes& planes, const Thresholds& thresholds,
                                                            std::span<const PixelClass> classes, unsigned threads) {
    std::size_t n = static_cast<std::size_t>(planes.width) * planes.height;
    if (classes.size() != n) {
        throw std::invalid_argument("measureByClassPlain: one class per pixel expected");
    }
    constexpr bool overall = false, plain = true;
    std::vector<ErrorStats> stats = measureAny(
        planes, thresholds, pixelClassCount, [classes](std::size_t i) { return static_cast<std::size_t>(classes[i]); },
        threads, overall, plain);
    std::array<ErrorStats, pixelClassCount> result;
    std::move(stats.begin(), stats.end(), result.begin());
    return result;
}

OverallAndClasses measureOverallAndByClass(const ChannelPlanes& planes, const Thresholds& thresholds,
                                           std::span<const PixelClass> classes, unsigned threads) {
    std::size_t n = static_cast<std::size_t>(planes.width) * planes.height;
    if (classes.size() != n) {
        throw std::invalid_argument("measureOverallAndByClass: one class per pixel expected");
    }
    constexpr bool overall = true, plain = false, keepCounters = true;
    std::vector<ErrorStats> stats =
        measureAny(planes, thresholds, pixelClassCount, ByClass{classes}, threads, overall, plain, keepCounters);
    OverallAndClasses result;
    std::move(stats.begin(), stats.begin() + pixelClassCount, result.byClass.begin());
    result.overall = std::move(stats.back());
    return result;
}

ErrorStats measureClass(const ChannelPlanes& planes, const Thresholds& thresholds, std::span<const PixelClass> classes,
                        PixelClass only, unsigned threads) {
    std::size_t n = static_cast<std::size_t>(planes.width) * planes.height;
    if (classes.size() != n) {
        throw std::invalid_argument("measureClass: one class per pixel expected");
    }
    constexpr bool overall = false, plain = false, keepCounters = true;
    return measureAny(planes, thresholds, 1, OnlyClass{classes, only}, threads, overall, plain, keepCounters)[0];
}

}  // namespace shadecheck::compare
