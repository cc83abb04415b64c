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

void PacketSamples::setBackground() {
    for (auto& channel : values) {
        for (float& value : channel) value = 0.0f;
    }
    for (float& id : values[primitiveId]) id = aov::noId;
    for (float& id : values[objectId]) id = aov::noId;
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
#if defined(__SSE2__)
            // A whole row to an aligned place (any frame whose width is a multiple of 4):
            // row r of each packet's block streamed straight out.
            if (columns == AovStrip::width && (reinterpret_cast<std::uintptr_t>(to) & 15u) == 0) {
                for (int k = 0; k < AovStrip::packets; ++k) {
                    _mm_stream_ps(to + 4 * k, _mm_load_ps(&strip.packet(k).values[c][4 * r]));
                }
                continue;
            }
#endif
            // Row r of each packet's block, side by side.
            alignas(16) float row[AovStrip::width];
            for (int k = 0; k < AovStrip::packets; ++k) {
                std::memcpy(row + 4 * k, &strip.packet(k).values[c][4 * r], 4 * sizeof(float));
            }
            streamRow(to, row, columns);
        }
    }
}

void AovWriter::fence() {
#if defined(__SSE2__)
    _mm_sfence();
#endif
}

}  // namespace shadecheck::raytrace
