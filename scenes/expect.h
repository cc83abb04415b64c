// A scene's `expect` line: a gate that `verify` checks for one shading mode.
#pragma once

#include <optional>
#include <span>
#include <string>
#include <string_view>

#include "scenes/scene_error.h"

namespace shadecheck::scenes {

enum class ShadingMode { flat, gouraud, phong };

enum class CompareOp { less, lessEqual, greater, greaterEqual, equal };

struct Expectation {
    ShadingMode mode;
    std::string metric;  // CLASS.METRIC, e.g. "interior.max", "missed_highlight.count"
    CompareOp op;
    double value;
    SourceLocation location;

    bool holdsFor(double measured) const;
};

// The gate vocabulary of the scene language: every CLASS.METRIC an `expect` line (and
// `verify --gate`) may name. compare/ computes each of them; a name not listed here
// is a parse error.
std::span<const std::string_view> gateMetricNames();

// The comparisons of `verify` a gate may pick by prefixing its metric,
// "model.interior.max": implementation (raster mode M against trace mode M), model
// (raster M against trace exact) and effects (trace exact without the effects the
// rasterizer cannot show against trace exact with them). Without a prefix, detector
// metrics read the model comparison and error statistics the implementation one.
std::span<const std::string_view> gateComparisonNames();

// A metric of gateMetricNames(), optionally behind one of gateComparisonNames() and a dot.
bool isGateMetric(std::string_view name);

std::string_view toString(ShadingMode mode);
std::string_view toString(CompareOp op);
std::optional<ShadingMode> parseShadingMode(std::string_view word);
std::optional<CompareOp> parseCompareOp(std::string_view word);

}  // namespace shadecheck::scenes
