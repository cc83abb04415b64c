// Whether a frame holds a NaN or an infinity in any channel, and where the first one is.
#pragma once

#include <cstddef>
#include <optional>
#include <string>

#include "image/frame.h"

namespace shadecheck::compare {

struct NonFiniteChannels {
    std::size_t values = 0;  // non-finite values over every channel
    // The first, scanning channels in the frame's order, pixels in scan order.
    std::string channel;
    int x = 0;
    int y = 0;
    float value = 0.0f;
};

// Every channel, not only the compared ones: a NaN in a normal or depth layer is as
// much a broken render as one in the color. nullopt when all values are finite.
std::optional<NonFiniteChannels> findNonFinite(const image::Frame& frame);

}  // namespace shadecheck::compare
