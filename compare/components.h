// 8-connected components of a pixel mask.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <span>
#include <vector>

#include "compare/pixel_buffer.h"

namespace shadecheck::compare {

struct Components {
    // Row-major, one per pixel: -1 where the mask is 0, else the component's number.
    // Components are numbered 0, 1, ... in scan order of their first pixel (row by row
    // from the top), so the numbering is deterministic.
    PixelBuffer<int> labels;
    int count = 0;
};

// The pixels [begin, end) of one row of a frame (indices into it): where a row's set
// pixels of a mask lie (a detector's: its eligible pixels, detector.h), from the first to
// one past the last, begin == end for a row without any.
struct RowStretch {
    std::size_t begin = 0;
    std::size_t end = 0;
    bool operator==(const RowStretch&) const = default;
};

// Each row whole: the stretches of a mask that may be set anywhere.
std::vector<RowStretch> wholeRows(int width, int height);

// Calls visit(i) for each set pixel i of mask[begin, end), in order: the same visits as
// a test of every byte, eight clear bytes skipped at once (detector masks are mostly
// clear, and a plane of labels is four times the bytes to read).
template <typename Visit>
void forEachSetIn(const std::uint8_t* mask, std::size_t begin, std::size_t end, Visit visit) {
    std::size_t i = begin;
    for (; i + 8 <= end; i += 8) {
        std::uint64_t word;
        std::memcpy(&word, mask + i, sizeof word);
        if (word == 0) continue;
        for (std::size_t j = i; j < i + 8; ++j) {
            if (mask[j]) visit(j);
        }
    }
    for (; i < end; ++i) {
        if (mask[i]) visit(i);
    }
}

// forEachSetIn over a whole row-major mask, or over its rows' stretches (in order),
// outside which it must be clear: a frame's background is then never read.
template <typename Visit>
void forEachSet(std::span<const std::uint8_t> mask, Visit visit) {
    forEachSetIn(mask.data(), 0, mask.size(), visit);
}
template <typename Visit>
void forEachSet(std::span<const std::uint8_t> mask, std::span<const RowStretch> rows, Visit visit) {
    for (const RowStretch& row : rows) forEachSetIn(mask.data(), row.begin, row.end, visit);
}

// Whether any pixel of a mask is set, within rows, outside which it is clear: an OR of
// every byte, a loop the compiler vectorizes (a search stopping at the first set byte
// tests them one by one).
inline bool anySet(std::span<const std::uint8_t> mask, std::span<const RowStretch> rows) {
    std::uint8_t any = 0;
    for (const RowStretch& row : rows) {
        for (std::size_t i = row.begin; i < row.end; ++i) any |= mask[i];
    }
    return any != 0;
}

// Pixels p and q are connected when both are set and q is one of p's 8 neighbours
// (diagonal steps connect: a one-pixel-wide diagonal highlight stays one region).
// mask is row-major, width * height entries, nonzero = set.
// Throws std::invalid_argument when mask.size() != width * height.
Components connectedComponents(std::span<const std::uint8_t> mask, int width, int height);

// The same, where neighbours connect only when they are also in the same group,
// group[p] == group[q] (an object id: the components of every object's mask at once).
// Throws std::invalid_argument when group.size() != mask.size() as well.
Components connectedComponents(std::span<const std::uint8_t> mask, std::span<const float> group, int width,
                               int height);

// Both with the labels written at the mask's set pixels only, the others left as the
// memory holds them (any value): for the detectors, which read labels only there
// (forEachSet), and are spared writing four bytes a pixel that nothing reads. `rows`
// (one stretch per row, in order) hold every set pixel: the mask is read outside them
// only next to set pixels.
Components componentsOfSet(std::span<const std::uint8_t> mask, int width, int height);
Components componentsOfSet(std::span<const std::uint8_t> mask, std::span<const RowStretch> rows, int width,
                           int height);
Components componentsOfSet(std::span<const std::uint8_t> mask, std::span<const float> group, int width, int height);
Components componentsOfSet(std::span<const std::uint8_t> mask, std::span<const float> group,
                           std::span<const RowStretch> rows, int width, int height);

}  // namespace shadecheck::compare
