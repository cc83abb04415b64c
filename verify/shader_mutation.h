// Mutation testing of the shader check (`shadecheck mutate --interface hw2|lecture`):
// each student bug of the interface's catalog (raster/user_mutants.h) planted in its
// reference shader and checked on the scenes as `verify --shader` checks a user's
// program. It proves the scenes (by default the shipped set) catch every bug.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "compare/gate.h"
#include "raster/user_mutants.h"
#include "raster/user_program.h"
#include "verify/scene_reading.h"

namespace shadecheck::verify {

// A mutant on each scene: the first gate its case did not pass (the bug caught), or
// nullopt (it passed clean there: the bug does not show, or a hole).
struct ShaderMutantRow {
    const raster::UserMutant* mutant = nullptr;
    std::vector<std::optional<compare::GateOutcome>> caughtBy;  // one per scene
    bool caught() const;  // on some scene
};

struct ShaderKillMatrix {
    raster::ShaderInterface shaderInterface = raster::ShaderInterface::hw2;
    std::vector<std::string> scenes;  // paths, as read
    std::vector<std::string> unread;  // scenes that could not be read or the interface refuses, each with why
    // Gates the unmutated reference does not pass: a check that alarms on a correct
    // shader proves nothing by alarming on a buggy one, so no mutant is run then.
    std::vector<std::string> falseAlarms;
    std::vector<ShaderMutantRow> rows;
    double seconds = 0.0;

    std::size_t caught() const;
    // The reference passes clean everywhere and every mutant is caught somewhere.
    bool complete() const { return falseAlarms.empty() && unread.empty() && caught() == rows.size(); }
};

ShaderKillMatrix runShaderKillMatrix(raster::ShaderInterface shaderInterface, const std::vector<SceneInput>& inputs);

// The matrix for a terminal: X caught (with the first gate under it), . passed clean,
// then the count.
std::string formatShaderKillMatrix(const ShaderKillMatrix& matrix);

}  // namespace shadecheck::verify
