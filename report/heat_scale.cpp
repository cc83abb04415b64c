// The heat map's log scale.
#include "report/heat_scale.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace shadecheck::report {

namespace {

// The automatic scale spans four decades below its top (heat_scale.h).
constexpr double autoDecades = 4.0;

// The smallest 10^k >= e. log10 can be off by an ulp around exact powers, hence the
// check on either side of its answer.
double decadeAtOrAbove(double e) {
    int k = static_cast<int>(std::ceil(std::log10(e)));
    if (std::pow(10.0, k) < e) ++k;
    if (std::pow(10.0, k - 1) >= e) --k;
    return std::pow(10.0, k);
}

}  // namespace

void validate(const HeatmapOptions& options) {
    auto check = [](const std::optional<double>& value, const char* name) {
        if (value && !(std::isfinite(*value) && *value > 0.0)) {
            throw std::invalid_argument(std::string("heat map ") + name + " must be finite and > 0, not " +
                                        std::to_string(*value));
        }
    };
    check(options.minError, "minError");
    check(options.maxError, "maxError");
    if (options.minError && options.maxError && !(*options.minError < *options.maxError)) {
        throw std::invalid_argument("heat map minError " + std::to_string(*options.minError) +
                                    " must be below maxError " + std::to_string(*options.maxError));
    }
}

HeatScale heatScale(std::span<const double> errors, const HeatmapOptions& options) {
    validate(options);
    const double factor = std::pow(10.0, autoDecades);
    HeatScale scale;
    if (options.maxError) {
        scale.maxError = *options.maxError;
    } else {
        double largest = 0.0;
        for (double e : errors) {
            if (std::isfinite(e)) largest = std::max(largest, e);
        }
        scale.maxError = largest > 0.0 ? decadeAtOrAbove(largest) : 1.0;
        if (options.minError) scale.maxError = std::max(scale.maxError, *options.minError * factor);
    }
    scale.minError = options.minError ? *options.minError : scale.maxError / factor;
    return scale;
}

double heatPosition(double error, const HeatScale& scale) {
    if (!(error > scale.minError)) return 0.0;  // 0 and below-scale errors, NaN too
    if (error >= scale.maxError) return 1.0;
    const double low = std::log10(scale.minError);
    return (std::log10(error) - low) / (std::log10(scale.maxError) - low);
}

}  // namespace shadecheck::report
