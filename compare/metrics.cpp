// Gate metric names and their lookup in a Result.
#include "compare/metrics.h"

#include <algorithm>
#include <iterator>

namespace shadecheck::compare {

namespace {

constexpr std::string_view names[] = {
    "overall.mean", "overall.rms", "overall.psnr", "overall.max", "overall.p99",
    "overall.pixels", "overall.fail_percent",
    "interior.mean", "interior.rms", "interior.psnr", "interior.max", "interior.p99",
    "interior.pixels", "interior.fail_percent",
    "edge.mean", "edge.rms", "edge.psnr", "edge.max", "edge.p99",
    "edge.pixels", "edge.fail_percent",
    "coverage.mean", "coverage.rms", "coverage.psnr", "coverage.max", "coverage.p99",
    "coverage.pixels", "coverage.fail_percent",
    "seam.mean", "seam.rms", "seam.psnr", "seam.max", "seam.p99",
    "seam.pixels", "seam.fail_percent",
    "missed_highlight.count", "missed_highlight.pixels",
    "missed_highlight.energy_lost", "missed_highlight.energy_added",
    "smeared_highlight.count", "smeared_highlight.pixels",
    "smeared_highlight.energy_lost", "smeared_highlight.energy_added",
    "faceting.count", "faceting.pixels",
    "faceting.energy_lost", "faceting.energy_added",
    "missed_light_pool.count", "missed_light_pool.pixels",
    "missed_light_pool.energy_lost", "missed_light_pool.energy_added",
    "smeared_light_pool.count", "smeared_light_pool.pixels",
    "smeared_light_pool.energy_lost", "smeared_light_pool.energy_added",
    "shadow.count", "shadow.pixels", "shadow.energy_lost", "shadow.energy_added",
    "reflection.count", "reflection.pixels", "reflection.energy_lost", "reflection.energy_added",
    "interior.specular.max", "interior.diffuse.max",
    "interior.excess", "seam.excess",
};

std::optional<double> statistic(const ErrorStats& s, std::string_view metric) {
    if (metric == "pixels") return static_cast<double>(s.size());
    if (metric == "mean") return s.mean;
    if (metric == "rms") return s.rms;
    if (metric == "psnr") return s.psnr;
    if (metric == "p99") return s.p99;
    if (metric == "fail_percent") return s.failPercent;
    if (metric == "max") {
        if (s.max) return s.max->error;
        return std::nullopt;
    }
    return std::nullopt;
}

std::optional<double> detector(const DetectorResult& d, std::string_view metric) {
    if (metric == "count") return static_cast<double>(d.count());
    if (metric == "pixels") return static_cast<double>(d.pixels);
    if (metric == "energy_lost") return d.energyLost;
    if (metric == "energy_added") return d.energyAdded;
    return std::nullopt;
}

}  // namespace

std::span<const std::string_view> metricNames() { return names; }

bool isMetricName(std::string_view name) {
    return std::find(std::begin(names), std::end(names), name) != std::end(names);
}

bool isDetectorMetric(std::string_view name) {
    return isMetricName(name) && (name.starts_with("missed_highlight.") || name.starts_with("smeared_highlight.") ||
                                  name.starts_with("faceting.") || name.starts_with("missed_light_pool.") ||
                                  name.starts_with("smeared_light_pool."));
}

bool isEffectMetric(std::string_view name) {
    return isMetricName(name) && (name.starts_with("shadow.") || name.starts_with("reflection."));
}

std::optional<double> metricValue(const Result& result, std::string_view name) {
    if (!isMetricName(name)) return std::nullopt;
    std::size_t dot = name.find('.');
    std::string_view subject = name.substr(0, dot);
    std::string_view metric = name.substr(dot + 1);

    if (subject == "overall") return statistic(result.overall, metric);
    if (subject == "interior" || subject == "edge" || subject == "coverage" || subject == "seam") {
        if (!result.classes) return std::nullopt;
        const ClassBreakdown& c = *result.classes;
        if (metric == "excess") return subject == "interior" ? c.interiorExcess : subject == "seam" ? c.seamExcess : std::nullopt;
        if (subject == "interior" && (metric == "diffuse.max" || metric == "specular.max")) {
            auto term = c.interiorTerms.find(std::string(metric.substr(0, metric.find('.'))));
            if (term == c.interiorTerms.end()) return std::nullopt;
            return statistic(term->second, "max");
        }
        const ErrorStats& s = subject == "interior" ? c.interior
                              : subject == "edge"   ? c.edge
                              : subject == "seam"   ? c.seam
                                                    : c.coverage;
        return statistic(s, metric);
    }
    if (subject == "shadow" || subject == "reflection") {
        if (!result.effectChanges) return std::nullopt;
        return detector(subject == "shadow" ? result.effectChanges->shadow : result.effectChanges->reflection, metric);
    }
    if (!result.artifacts) return std::nullopt;
    const Artifacts& a = *result.artifacts;
    const DetectorResult& d = subject == "missed_highlight"     ? a.missedHighlight
                              : subject == "smeared_highlight"  ? a.smearedHighlight
                              : subject == "missed_light_pool"  ? a.missedLightPool
                              : subject == "smeared_light_pool" ? a.smearedLightPool
                                                                : a.faceting;
    return detector(d, metric);
}

}  // namespace shadecheck::compare
