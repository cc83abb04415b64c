#include "image/zlib_stream.h"

#include <memory>
#include <stdexcept>
#include <string>

#include <libdeflate.h>

namespace shadecheck::image {
namespace {

struct FreeCompressor {
    void operator()(libdeflate_compressor* c) const { libdeflate_free_compressor(c); }
};

}  // namespace

std::vector<std::uint8_t> zlibCompress(std::span<const std::uint8_t> bytes, int level) {
    if (level < 1 || level > 12) throw std::invalid_argument("zlibCompress: level " + std::to_string(level) + " is not 1-12");
    const std::unique_ptr<libdeflate_compressor, FreeCompressor> compressor(libdeflate_alloc_compressor(level));
    if (!compressor) throw std::bad_alloc();
    std::vector<std::uint8_t> out(libdeflate_zlib_compress_bound(compressor.get(), bytes.size()));
    const std::size_t size = libdeflate_zlib_compress(compressor.get(), bytes.data(), bytes.size(), out.data(), out.size());
    if (size == 0) throw std::runtime_error("zlibCompress: the bound was too small");  // cannot happen: it is the bound
    out.resize(size);
    return out;
}

}  // namespace shadecheck::image
