#include "compare/finite_check.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>

namespace shadecheck::compare {

std::optional<NonFiniteChannels> findNonFinite(const image::Frame& frame) {
    std::optional<NonFiniteChannels> found;
    for (const std::string& name : frame.channelNames()) {
        std::span<const float> values = frame.channel(name);
        // NaN and the infinities are the floats whose exponent bits are all set: counted
        // by a loop without branches, which the compiler vectorizes (a frame's channels
        // are all finite nearly always); the first sought only in a channel holding one.
        std::size_t count = 0;
        for (const float v : values) count += (std::bit_cast<std::uint32_t>(v) & 0x7f800000u) == 0x7f800000u;
        if (count == 0) continue;
        if (!found) {
            const auto first = std::find_if(values.begin(), values.end(), [](float v) { return !std::isfinite(v); });
            const auto i = static_cast<std::size_t>(first - values.begin());
            found = NonFiniteChannels{0, name, static_cast<int>(i % frame.width()), static_cast<int>(i / frame.width()),
                                      *first};
        }
        found->values += count;
    }
    return found;
}

}  // namespace shadecheck::compare
