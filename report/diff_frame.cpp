// Per-pixel error magnitudes and the difference frame.
#include "report/diff_frame.h"

#include "image/exr_io.h"
#include "image/image_error.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace shadecheck::report {

namespace {

void checkFrame(const compare::Result& result, const image::Frame& frame, const char* which) {
    if (frame.width() != result.width || frame.height() != result.height) {
        throw std::invalid_argument(std::string(which) + " frame is " + std::to_string(frame.width()) +
                                    "x" + std::to_string(frame.height()) + ", the result " +
                                    std::to_string(result.width) + "x" + std::to_string(result.height));
    }
    for (const std::string& name : result.channels) {
        if (!frame.hasChannel(name)) {
            throw std::invalid_argument(std::string(which) + " frame lacks compared channel " + name);
        }
    }
}

}  // namespace

std::vector<double> pixelErrors(const compare::Result& result, const image::Frame& reference,
                                const image::Frame& test) {
    checkFrame(result, reference, "reference");
    checkFrame(result, test, "test");
    std::vector<double> errors(reference.pixelCount(), 0.0);
    for (const std::string& name : result.channels) {
        std::span<const float> r = reference.channel(name);
        std::span<const float> t = test.channel(name);
        for (std::size_t i = 0; i < errors.size(); ++i) {
            // Once NaN, a pixel stays NaN: std::max would drop it (NaN compares false).
            if (std::isnan(errors[i])) continue;
            if (!std::isfinite(r[i]) || !std::isfinite(t[i])) {
                errors[i] = std::numeric_limits<double>::quiet_NaN();
                continue;
            }
            // Exact when the floats' exponents are at most 28 apart (24 + 28 + 1 bits fit
            // a double's 53); farther apart, rounded once, by half a double ulp at most.
            errors[i] = std::max(errors[i], std::abs(static_cast<double>(t[i]) - r[i]));
        }
    }
    return errors;
}

image::Frame diffFrame(const compare::Result& result, const image::Frame& reference,
                       const image::Frame& test) {
    const std::vector<double> errors = pixelErrors(result, reference, test);
    for (const std::string& name : result.channels) {
        if (name == diffErrorChannel || name == diffClassChannel) {
            throw std::invalid_argument("compared channel '" + name +
                                        "' clashes with the difference frame's own channel");
        }
    }
    image::Frame diff(result.width, result.height);
    std::vector<float> magnitude(errors.size(), 0.0f);
    for (const std::string& name : result.channels) {
        std::span<const float> r = reference.channel(name);
        std::span<const float> t = test.channel(name);
        std::span<float> d = diff.addChannel(name);
        for (std::size_t i = 0; i < d.size(); ++i) {
            // IEEE float subtraction: the exact difference, rounded once.
            d[i] = t[i] - r[i];
            magnitude[i] = std::max(magnitude[i], std::abs(d[i]));
        }
    }
    // From the rounded differences, so the file keeps error = max |channel| exactly.
    std::span<float> error = diff.addChannel(std::string(diffErrorChannel));
    for (std::size_t i = 0; i < errors.size(); ++i) {
        error[i] = std::isnan(errors[i]) ? std::numeric_limits<float>::quiet_NaN() : magnitude[i];
    }
    std::string description =
        "compared channels hold test - reference; error = max over them of |test - reference| "
        "(NaN where a value is not finite)";
    if (!result.pixelClasses.empty()) {
        std::span<float> cls = diff.addChannel(std::string(diffClassChannel));
        if (result.pixelClasses.size() != cls.size()) {
            throw std::invalid_argument("result has " + std::to_string(result.pixelClasses.size()) +
                                        " pixel classes for " + std::to_string(cls.size()) + " pixels");
        }
        std::transform(result.pixelClasses.begin(), result.pixelClasses.end(), cls.begin(),
                       [](compare::PixelClass c) { return static_cast<float>(c); });
        description += "; class: 0 interior, 1 edge, 2 coverage, 3 background";
    }
    diff.metadata()[std::string(diffMetadataKey)] = description;
    return diff;
}

void writeDiff(const compare::Result& result, const image::Frame& reference, const image::Frame& test,
               const std::filesystem::path& path) {
    image::Frame diff = [&] {
        try {
            return diffFrame(result, reference, test);
        } catch (const std::invalid_argument& error) {
            throw image::ImageError(path, std::string("cannot write the difference frame: ") + error.what());
        }
    }();
    image::writeExr(diff, path);
}

}  // namespace shadecheck::report
