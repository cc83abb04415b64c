// Every channel of a frame as raw bytes, in channel-name order: two frames have the same
// bytes exactly when every value has the same bits (the determinism tests compare them).
#pragma once

#include <span>
#include <string>

#include "image/frame.h"

namespace shadecheck::test_support {

inline std::string frameBytes(const image::Frame& frame) {
    std::string bytes;
    for (const std::string& name : frame.channelNames()) {
        const std::span<const float> values = frame.channel(name);
        bytes.append(reinterpret_cast<const char*>(values.data()), values.size_bytes());
    }
    return bytes;
}

}  // namespace shadecheck::test_support
