#include "raytrace/aov_strip.h"

#include <cstdint>
#include <cstring>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

#include "image/aov.h"

namespace shadecheck::raytrace {

namespace aov = image::aov;

namespace {

// Copies n floats to the frame with non-temporal stores where it can: the trace
// writes the frame once and never reads it back, so fetching each line before
// overwriting it (what an ordinary store does) would only add half again to the
// memory traffic of a 1024 x 1024 frame's 88 MB.
void streamRow(float* to, const float* from, int n) {
    int i = 0;
#if defined(__SSE2__)
    for (; i < n && (reinterpret_cast<std::uintptr_t>(to + i) & 15u) != 0; ++i) to[i] = from[i];
    for (; i + 4 <= n; i += 4) _mm_stream_ps(to + i, _mm_loadu_ps(from + i));
#endif
    for (; i < n; ++i) to[i] = from[i];
}

}  // namespace

AovStrip::AovStrip() : values(channelCount * planePitch) {}

void PacketSamples::setBackground(int lane) {
    for (auto& channel : values) channel[lane] = 0.0f;
    values[primitiveId][lane] = aov::noId;
    values[objectId][lane] = aov::noId;
}

void AovStrip::put(int x, const PacketSamples& samples) {
    static_assert(PacketSamples::lanes == 4 * height);
    for (int c = 0; c < channelCount; ++c) {
        for (int row = 0; row < height; ++row) {
            std::memcpy(plane(c) + static_cast<std::size_t>(row) * width + static_cast<std::size_t>(x),
                        &samples.values[c][4 * row], 4 * sizeof(float));
        }
    }
}

AovWriter::AovWriter(image::Frame& frame) : frameWidth(frame.width()) {
    for (const auto* layer : {&aov::color, &aov::ambient, &aov::diffuse, &aov::specular, &aov::normal, &aov::position}) {
        for (std::string_view name : *layer) bases.push_back(frame.channel(name).data());
    }
    for (std::string_view name : {aov::coverage, aov::depth, aov::primitiveId, aov::objectId}) {
        bases.push_back(frame.channel(name).data());
    }
}

void AovWriter::write(const AovStrip& strip, int x0, int y0, int columns, int rows) const {
    for (int c = 0; c < AovStrip::channelCount; ++c) {
        for (int r = 0; r < rows; ++r) {
            float* to = bases[static_cast<std::size_t>(c)] +
                        static_cast<std::size_t>(y0 + r) * static_cast<std::size_t>(frameWidth) + x0;
            streamRow(to, strip.row(c, r), columns);
        }
    }
}

void AovWriter::fence() {
#if defined(__SSE2__)
    _mm_sfence();
#endif
}

}  // namespace shadecheck::raytrace
