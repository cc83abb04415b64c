#include "scenes/expect.h"

#include <algorithm>
#include <iterator>

namespace shadecheck::scenes {

namespace {

// Pixel classes (compare's error-by-cause) carry error statistics in linear units;
// artifact detectors carry region counts, pixel counts and specular energy.
constexpr std::string_view metricNames[] = {
    "overall.mean", "overall.rms", "overall.psnr", "overall.max", "overall.p99",
    "overall.pixels", "overall.fail_percent",
    "interior.mean", "interior.rms", "interior.psnr", "interior.max", "interior.p99",
    "interior.pixels", "interior.fail_percent",
    "edge.mean", "edge.rms", "edge.psnr", "edge.max", "edge.p99",
    "edge.pixels", "edge.fail_percent",
    "coverage.mean", "coverage.rms", "coverage.psnr", "coverage.max", "coverage.p99",
    "coverage.pixels", "coverage.fail_percent",
    "missed_highlight.count", "missed_highlight.pixels",
    "missed_highlight.energy_lost", "missed_highlight.energy_added",
    "smeared_highlight.count", "smeared_highlight.pixels",
    "smeared_highlight.energy_lost", "smeared_highlight.energy_added",
    "faceting.count", "faceting.pixels",
    "faceting.energy_lost", "faceting.energy_added",
    "interior.specular.max", "interior.diffuse.max",
};

constexpr std::string_view comparisonNames[] = {"implementation", "model", "effects"};

bool isListed(std::span<const std::string_view> list, std::string_view name) {
    return std::find(list.begin(), list.end(), name) != list.end();
}

}  // namespace

bool Expectation::holdsFor(double measured) const {
    switch (op) {
    case CompareOp::less: return measured < value;
    case CompareOp::lessEqual: return measured <= value;
    case CompareOp::greater: return measured > value;
    case CompareOp::greaterEqual: return measured >= value;
    case CompareOp::equal: return measured == value;
    }
    return false;
}

std::span<const std::string_view> gateMetricNames() { return metricNames; }

std::span<const std::string_view> gateComparisonNames() { return comparisonNames; }

bool isGateMetric(std::string_view name) {
    if (isListed(metricNames, name)) return true;
    std::size_t dot = name.find('.');
    return dot != std::string_view::npos && isListed(comparisonNames, name.substr(0, dot)) &&
           isListed(metricNames, name.substr(dot + 1));
}

std::string_view toString(ShadingMode mode) {
    switch (mode) {
    case ShadingMode::flat: return "flat";
    case ShadingMode::gouraud: return "gouraud";
    case ShadingMode::phong: return "phong";
    }
    return "?";
}

std::string_view toString(CompareOp op) {
    switch (op) {
    case CompareOp::less: return "<";
    case CompareOp::lessEqual: return "<=";
    case CompareOp::greater: return ">";
    case CompareOp::greaterEqual: return ">=";
    case CompareOp::equal: return "==";
    }
    return "?";
}

std::optional<ShadingMode> parseShadingMode(std::string_view word) {
    for (ShadingMode mode : {ShadingMode::flat, ShadingMode::gouraud, ShadingMode::phong}) {
        if (word == toString(mode)) return mode;
    }
    return std::nullopt;
}

std::optional<CompareOp> parseCompareOp(std::string_view word) {
    for (CompareOp op : {CompareOp::less, CompareOp::lessEqual, CompareOp::greater,
                         CompareOp::greaterEqual, CompareOp::equal}) {
        if (word == toString(op)) return op;
    }
    return std::nullopt;
}

}  // namespace shadecheck::scenes
