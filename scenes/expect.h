// A scene's `expect` line: a gate that `verify` checks for one shading mode.
#pragma once

#include <optional>
#include <string>
#include <string_view>

#include "scenes/scene_error.h"

namespace shadecheck::scenes {

enum class ShadingMode { flat, gouraud, phong };

// A word of a scene line and where it was written, for messages about it.
struct LocatedWord {
    std::string text;
    SourceLocation location;
};

// `expect MODE METRIC OP VALUE`, kept as written: the gate grammar (metric names,
// operators, bounds) is compare's, and verify reads the three words with it, so an
// error still points at the word (verify/gates.h, expectedGates).
struct Expectation {
    ShadingMode mode = ShadingMode::phong;
    LocatedWord metric;  // [COMPARISON.]CLASS.METRIC, e.g. "interior.max", "model.missed_highlight.count"
    LocatedWord op;      // "<=", ...
    LocatedWord bound;   // "1e-4", ...
    SourceLocation location;  // the line

    std::string gateText() const;  // "interior.max <= 1e-4"
};

std::string_view toString(ShadingMode mode);
std::optional<ShadingMode> parseShadingMode(std::string_view word);

}  // namespace shadecheck::scenes
