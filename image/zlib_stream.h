// zlib streams (RFC 1950: what PNG's IDAT and the browser's DecompressionStream('deflate')
// read), made by libdeflate, for the PNG writer and the report page's blobs.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

namespace shadecheck::image {

// level 1 (fastest) to 12 (smallest). Why libdeflate and not zlib: at level 9 it is as
// small and faster (the demo's report: 16.7 s instead of 22.3 s, its page 4.89 MB either
// way). Deterministic: the same bytes and level give the same stream. Throws
// std::invalid_argument for a level out of range.
std::vector<std::uint8_t> zlibCompress(std::span<const std::uint8_t> bytes, int level);

}  // namespace shadecheck::image
