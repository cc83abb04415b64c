// The bugs students make in a hw2 fragment shader, planted in raster/shaders/hw2_reference.frag:
// the shader diagnosis renders each and names those the user's frame behaves like.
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

// The catalog for an interface (hw2 only; empty for lecture).
std::span<const UserMutant> userMutants(ShaderInterface shaderInterface);

// hw2_reference.frag with the mutant's edits, with hw2's own vertex shader. Throws
// std::logic_error naming the mutant when an edit's text does not occur (a stale
// mutant would be the reference itself).
UserProgram mutantProgram(const UserMutant& mutant);

}  // namespace shadecheck::raster
