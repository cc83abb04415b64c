// The --effects option: which of the effects a scene calls for the tracer simulates.
#pragma once

#include <string_view>

#include "scenes/scene.h"

namespace shadecheck::cli {

// "all", "none", or a comma-separated subset of attenuation,shadows,reflection,spot.
// Throws CLI::ValidationError naming the bad word.
scenes::Effects parseEffectsList(std::string_view text);

}  // namespace shadecheck::cli
