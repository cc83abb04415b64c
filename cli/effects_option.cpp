#include "cli/effects_option.h"

#include <CLI/CLI.hpp>

namespace shadecheck::cli {

scenes::Effects parseEffectsList(std::string_view text) {
    if (text == "all") return scenes::Effects::all();
    scenes::Effects effects;
    if (text == "none") return effects;
    std::size_t start = 0;
    while (start <= text.size()) {
        std::size_t comma = std::min(text.find(',', start), text.size());
        std::string_view word = text.substr(start, comma - start);
        if (word == "attenuation") effects.attenuation = true;
        else if (word == "shadows") effects.shadows = true;
        else if (word == "reflection") effects.reflection = true;
        else if (word == "spot") effects.spotLights = true;
        else {
            throw CLI::ValidationError("--effects", "unknown effect '" + std::string(word) +
                                                        "' (all, none, or a list of attenuation,shadows,reflection,spot)");
        }
        start = comma + 1;
    }
    return effects;
}

}  // namespace shadecheck::cli
