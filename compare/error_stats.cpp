// Two passes over the pixels: idiff's sums, counts and maximum plus a histogram of the
// per-pixel error (pass 1), then the values of the one histogram bucket that holds the
// 99th percentile (pass 2).
#include "compare/error_stats.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <type_traits>

#include "compare/rank_histogram.h"

namespace shadecheck::compare {

namespace {

struct Accumulator {
    // Per channel, so that the additions form independent chains (a 4K frame is 25M of
    // them); combined in channel order at the end, so still deterministic.
    std::vector<double> sum;
    std::vector<double> sumSquares;
    std::size_t pixels = 0;
    std::size_t nonFinite = 0;
    std::size_t warn = 0;
    std::size_t fail = 0;
    double maxError = -1.0;  // below any difference, so the first measured pixel sets it
    double peak = 1.0;       // max(1, largest |value|), for the PSNR
    std::size_t maxPixel = 0;
    std::size_t maxChannel = 0;
    RankHistogram errors;    // of the per-pixel error e, for the percentile
    std::optional<NonFiniteValue> firstNonFinite;

    explicit Accumulator(std::size_t channels) : sum(channels, 0.0), sumSquares(channels, 0.0) {}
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

    bool finite(std::size_t i) const {
        bool ok = true;
        for (std::size_t c = 0; c < count(); ++c) {
            ok = ok && std::isfinite(reference[c][i]) && std::isfinite(test[c][i]);
        }
        return ok;
    }

    // The per-pixel error e = max over channels of |t - r|, computed exactly as in
    // addRun so that pass 2 finds the values pass 1 counted. Both values are floats,
    // so their difference is exact in double (for any exponent gap under 29 bits).
    double pixelError(std::size_t i) const {
        double e = 0.0;
        for (std::size_t c = 0; c < count(); ++c) {
            e = std::max(e, std::fabs(static_cast<double>(test[c][i]) - reference[c][i]));
        }
        return e;
    }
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

// Pixels [begin, end) into the accumulator. The sums, maximum and counts live in local
// variables for the whole run, which the compiler keeps in registers (the accumulator's
// members it cannot: they might alias), and with the channel count fixed (1 to 4) the
// loops over channels unroll: that is most of the speed of a 4K compare. The maximum
// keeps the first in scan order (strict >), and sums merge in run order.
template <std::size_t Fixed>
void addRun(Accumulator& acc, const ChannelPlanes& named, const Planes<Fixed>& p,
            const Thresholds& t, std::size_t begin, std::size_t end) {
    using Sums = std::conditional_t<Fixed == 0, std::vector<double>, std::array<double, Fixed>>;
    const std::size_t channels = p.count();
    Sums sum{};
    Sums sumSquares{};
    if constexpr (Fixed == 0) {
        sum.assign(channels, 0.0);
        sumSquares.assign(channels, 0.0);
    }
    double maxError = acc.maxError;
    std::size_t maxPixel = acc.maxPixel;
    std::size_t maxChannel = acc.maxChannel;
    double peak = acc.peak;
    std::size_t pixels = 0, warn = 0, fail = 0;
    for (std::size_t i = begin; i < end; ++i) {
        if (!p.finite(i)) {
            if (acc.nonFinite++ == 0) acc.firstNonFinite = nonFiniteAt(named, i);
            continue;
        }
        double pixelError = 0.0;
        bool warns = false;
        bool fails = false;
        for (std::size_t c = 0; c < channels; ++c) {
            double r = p.reference[c][i];
            double v = p.test[c][i];
            double d = std::fabs(v - r);  // exact: see Planes::pixelError
            sum[c] += d;
            sumSquares[c] += d * d;
            if (d > maxError) {
                maxError = d;
                maxPixel = i;
                maxChannel = c;
            }
            pixelError = std::max(pixelError, d);
            peak = std::max(peak, std::max(std::fabs(r), std::fabs(v)));
            warns = warns || exceeds(d, r, v, t.warn, t.warnRelative);
            fails = fails || exceeds(d, r, v, t.fail, t.failRelative);
        }
        ++pixels;
        warn += warns;
        fail += fails;
        acc.errors.add(pixelError);
    }
    for (std::size_t c = 0; c < channels; ++c) {
        acc.sum[c] += sum[c];
        acc.sumSquares[c] += sumSquares[c];
    }
    acc.maxError = maxError;
    acc.maxPixel = maxPixel;
    acc.maxChannel = maxChannel;
    acc.peak = peak;
    acc.pixels += pixels;
    acc.warn += warn;
    acc.fail += fail;
}

ErrorStats finish(const Accumulator& acc, const ChannelPlanes& p) {
    ErrorStats s;
    s.pixels = acc.pixels;
    s.nonFinitePixels = acc.nonFinite;
    s.firstNonFinite = acc.firstNonFinite;
    s.warnPixels = acc.warn;
    s.failPixels = acc.fail;
    if (acc.pixels == 0) return s;
    double sum = 0.0;
    double sumSquares = 0.0;
    for (std::size_t c = 0; c < acc.sum.size(); ++c) {
        sum += acc.sum[c];
        sumSquares += acc.sumSquares[c];
    }
    double values = static_cast<double>(acc.pixels) * static_cast<double>(p.names.size());
    s.mean = sum / values;
    s.rms = std::sqrt(sumSquares / values);
    s.peak = acc.peak;
    s.psnr = *s.rms > 0.0 ? 20.0 * std::log10(acc.peak / *s.rms)
                          : std::numeric_limits<double>::infinity();
    s.warnPercent = 100.0 * static_cast<double>(acc.warn) / static_cast<double>(acc.pixels);
    s.failPercent = 100.0 * static_cast<double>(acc.fail) / static_cast<double>(acc.pixels);
    MaxError m;
    m.error = acc.maxError;
    m.x = static_cast<int>(acc.maxPixel % p.width);
    m.y = static_cast<int>(acc.maxPixel / p.width);
    m.channel = p.names[acc.maxChannel];
    for (std::size_t c = 0; c < p.names.size(); ++c) {
        m.reference.push_back(p.reference[c][acc.maxPixel]);
        m.test.push_back(p.test[c][acc.maxPixel]);
    }
    s.max = std::move(m);
    return s;
}

// Statistics of the pixels grouped by labelOf(i) in [0, labels).
template <std::size_t Fixed, typename LabelOf>
std::vector<ErrorStats> measureLabelled(const ChannelPlanes& named, const Thresholds& t,
                                        std::size_t labels, LabelOf labelOf) {
    const Planes<Fixed> p(named);
    const std::size_t n = static_cast<std::size_t>(named.width) * named.height;
    std::vector<Accumulator> acc(labels, Accumulator(named.names.size()));
    // Runs of pixels with the same label (a whole frame, or a row's stretch of a class).
    for (std::size_t begin = 0; begin < n;) {
        std::size_t label = labelOf(begin);
        std::size_t end = begin + 1;
        while (end < n && labelOf(end) == label) ++end;
        addRun(acc[label], named, p, t, begin, end);
        begin = end;
    }

    // p99 by nearest rank, k = ceil(0.99 N) = (99 N + 99) / 100 in integers: pass 2
    // collects the values of each label's bucket holding rank k.
    std::vector<RankHistogram::Position> where(labels);
    std::vector<std::vector<double>> bucket(labels);
    bool any = false;
    for (std::size_t l = 0; l < labels; ++l) {
        if (acc[l].pixels == 0) continue;
        where[l] = acc[l].errors.locate((99 * acc[l].pixels + 99) / 100);
        any = true;
    }
    if (any) {
        for (std::size_t i = 0; i < n; ++i) {
            std::size_t l = labelOf(i);
            if (acc[l].pixels == 0 || !p.finite(i)) continue;
            double e = p.pixelError(i);
            if (RankHistogram::bucketOf(e) == where[l].bucket) bucket[l].push_back(e);
        }
    }
    std::vector<ErrorStats> stats;
    for (std::size_t l = 0; l < labels; ++l) {
        stats.push_back(finish(acc[l], named));
        if (acc[l].pixels > 0) stats.back().p99 = selectRank(bucket[l], where[l].rankInBucket);
    }
    return stats;
}

// measureLabelled with the channel count fixed at compile time for 1 to 4 channels.
template <typename LabelOf>
std::vector<ErrorStats> measureAny(const ChannelPlanes& named, const Thresholds& t,
                                   std::size_t labels, LabelOf labelOf) {
    switch (named.names.size()) {
    case 1: return measureLabelled<1>(named, t, labels, labelOf);
    case 2: return measureLabelled<2>(named, t, labels, labelOf);
    case 3: return measureLabelled<3>(named, t, labels, labelOf);
    case 4: return measureLabelled<4>(named, t, labels, labelOf);
    default: return measureLabelled<0>(named, t, labels, labelOf);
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

ErrorStats measure(const ChannelPlanes& planes, const Thresholds& thresholds) {
    return measureAny(planes, thresholds, 1, [](std::size_t) { return std::size_t{0}; })[0];
}

std::array<ErrorStats, pixelClassCount> measureByClass(const ChannelPlanes& planes,
                                                       const Thresholds& thresholds,
                                                       std::span<const PixelClass> classes) {
    std::size_t n = static_cast<std::size_t>(planes.width) * planes.height;
    if (classes.size() != n) {
        throw std::invalid_argument("measureByClass: one class per pixel expected");
    }
    std::vector<ErrorStats> stats =
        measureAny(planes, thresholds, pixelClassCount,
                        [classes](std::size_t i) { return static_cast<std::size_t>(classes[i]); });
    std::array<ErrorStats, pixelClassCount> result;
    std::move(stats.begin(), stats.end(), result.begin());
    return result;
}

}  // namespace shadecheck::compare
