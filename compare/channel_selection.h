// Which channels of two frames are compared, and in what order.
#pragma once

#include <span>
#include <string>
#include <vector>

#include "image/frame.h"

namespace shadecheck::compare {

struct ChannelSelection {
    std::vector<std::string> compared;         // in report order (see selectChannels)
    std::vector<std::string> onlyInReference;  // present in one frame only: never compared,
    std::vector<std::string> onlyInTest;       // listed so that a report can say so
};

// A render frame is one that carries AOV layers beside its color: R, G and B plus any of
// primID, objectID or a channel of the ambient, diffuse, specular, N or P layers.
bool isRenderFrame(const image::Frame& frame);

// Channels are matched by name (idiff matches them by position, so R against X passes
// there). With `requested` empty the default is:
//   - both frames are render frames: the color R, G, B (A, ids, normals and depth are
//     not errors of shading; coverage is measured by the pixel classes instead);
//   - otherwise every channel the two frames have in common.
// With `requested` given, exactly those, in that order, each of which must be in both
// frames. The default selection is ordered R, G, B, A first (those selected), then the
// rest in the reference frame's order; for frames read from EXR (sorted by name) that is
// OpenImageIO's order too, so the max-error channel and "values are" lists match idiff's.
// Throws NotComparableError (channels) when nothing is in common, or when a requested
// channel is missing from either frame; std::invalid_argument for a requested name given
// twice.
ChannelSelection selectChannels(const image::Frame& reference, const image::Frame& test,
                                std::span<const std::string> requested = {});

}  // namespace shadecheck::compare
