#include "compare/finite_check.h"

#include <cmath>

namespace shadecheck::compare {

std::optional<NonFiniteChannels> findNonFinite(const image::Frame& frame) {
    std::optional<NonFiniteChannels> found;
    for (const std::string& name : frame.channelNames()) {
        std::span<const float> values = frame.channel(name);
        for (std::size_t i = 0; i < values.size(); ++i) {
            if (std::isfinite(values[i])) continue;
            if (!found) {
                found = NonFiniteChannels{0, name, static_cast<int>(i % frame.width()),
                                          static_cast<int>(i / frame.width()), values[i]};
            }
            ++found->values;
        }
    }
    return found;
}

}  // namespace shadecheck::compare
