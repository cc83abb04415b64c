// A per-pixel working buffer of compare/ (masks, component labels).
#pragma once

#include <vector>

#include "image/plane_allocator.h"

namespace shadecheck::compare {

// From image's plane allocator, which keeps freed blocks for the next one of their size:
// a comparison's masks and labels are made and dropped several times over, and fresh
// memory costs about 7 us per 4 KiB page here (PLATFORM_FACTS.md), more than the work
// done in it. Construct with a value (PixelBuffer<int>(n, -1)): the allocator leaves
// default-constructed elements unwritten.
template <typename T>
using PixelBuffer = std::vector<T, image::PlaneAllocator<T>>;

}  // namespace shadecheck::compare
