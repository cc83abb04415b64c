// The gate metrics CLASS.METRIC that scene files and --gate name, read off a Result.
#pragma once

#include <optional>
#include <span>
#include <string_view>

#include "compare/result.h"

namespace shadecheck::compare {

// Every name metricValue knows, in a fixed order: the gate vocabulary of `expect` lines,
// `verify --gate` and `compare` (docs/scene-language.md lists them):
//   overall|interior|edge|coverage|seam . mean|rms|psnr|max|p99|pixels|fail_percent
//   interior.diffuse.max, interior.specular.max
//   interior.excess, seam.excess: the error beyond the local slope (gradient_excess.h)
//   missed_highlight|smeared_highlight|faceting|missed_light_pool|smeared_light_pool|
//   shadow|reflection . count|pixels|energy_lost|energy_added
std::span<const std::string_view> metricNames();

bool isMetricName(std::string_view name);

// A metric of an artifact detector (missed_highlight.*, smeared_highlight.*, faceting.*,
// missed_light_pool.*, smeared_light_pool.*): artifacts exist only against the true
// surface, so verify reads these on its model comparison unless a gate names another.
bool isDetectorMetric(std::string_view name);

// A metric of the effects' regions (shadow.*, reflection.*): verify's effects comparison.
bool isEffectMetric(std::string_view name);

// The value of a metric, or nullopt when it cannot be computed for this result, which a
// gate must treat as an error, never as zero:
//   - the class is empty (pixels = 0): every figure but `pixels`;
//   - the frames have no pixel classes (no A/objectID/primID): every interior, edge and
//     coverage metric, `pixels` included;
//   - the layer is missing from a frame: interior.diffuse.max, interior.specular.max;
//   - the detectors did not run (no specular layer): every detector metric;
//   - the name is unknown (isMetricName is false).
// CLASS.pixels counts the class's pixels, NaN pixels included; CLASS.fail_percent is
// failPercent (percent of the measured pixels); psnr may be +inf (identical pixels).
// Detector metrics are totals over the reported regions: count = number of regions,
// pixels = their pixels, energy_lost / energy_added = the sums defined in detector.h.
std::optional<double> metricValue(const Result& result, std::string_view name);

}  // namespace shadecheck::compare
