// Which course dialect (hw2 or hw3) a scene is written in, and the lines that show it.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "scenes/lexer.h"
#include "scenes/scene.h"

namespace shadecheck::scenes {

struct DialectDecision {
    Dialect dialect = Dialect::hw3;
    DialectSource source = DialectSource::defaulted;
    std::string reason;  // completes "this scene is hw2 (...)", e.g. "'light' at line 9"
};

// The command line wins; then a well-formed `dialect` line at the top; then the first
// dialect-specific command; a scene with none is hw3.
DialectDecision decideDialect(const std::vector<Line>& lines, std::optional<Dialect> commandLine);

// Throws SceneError at `line` if it is written in the other dialect.
void checkDialect(const Line& line, const DialectDecision& decision, const std::string& file);

}  // namespace shadecheck::scenes
