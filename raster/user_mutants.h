// The bugs students make in a course fragment shader, planted in the interface's
// reference shader (raster/shaders/hw2_reference.frag, lecture_reference.frag): the
// shader diagnosis renders each and names those the user's frame behaves like, and
// `mutate --interface` proves the shipped scenes catch every one.
#pragma once

#include <span>
#include <string_view>
#include <utility>
#include <vector>

#include "raster/user_program.h"

namespace shadecheck::raster {

struct UserMutant {
    std::string_view name;         // "emission-missing"
    std::string_view description;  // the bug in one line
    std::vector<std::pair<std::string_view, std::string_view>> edits;  // find -> replace, each must occur
};

// The catalog for an interface.
std::span<const UserMutant> userMutants(ShaderInterface shaderInterface);

// The interface's correct reference shader with its own vertex shader.
UserProgram referenceProgram(ShaderInterface shaderInterface);

// The reference with the mutant's edits. Throws std::logic_error naming the mutant when
// an edit's text does not occur (a stale mutant would be the reference itself).
UserProgram mutantProgram(ShaderInterface shaderInterface, const UserMutant& mutant);

}  // namespace shadecheck::raster
