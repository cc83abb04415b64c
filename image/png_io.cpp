// PNG out for looking at renders; EXR, PNG or JPEG in.
#include "image/png_io.h"

#include <algorithm>
#include <array>
#include <climits>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <stb_image.h>
#include <stb_image_write.h>
#include <zlib.h>

#include "image/exr_io.h"
#include "image/file_access.h"
#include "image/image_error.h"
#include "image/zlib_stream.h"

namespace shadecheck::image {

namespace fs = std::filesystem;

namespace {

constexpr std::array<unsigned char, 8> pngMagic{0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
constexpr std::array<unsigned char, 3> jpegMagic{0xff, 0xd8, 0xff};
// Every PNG ends with the same empty IEND chunk: length 0, "IEND", its CRC.
constexpr std::array<unsigned char, 12> pngEnd{
    0, 0, 0, 0, 'I', 'E', 'N', 'D', 0xae, 0x42, 0x60, 0x82};

template <std::size_t n>
bool startsWith(std::span<const unsigned char> bytes, const std::array<unsigned char, n>& magic) {
    return bytes.size() >= n && std::equal(magic.begin(), magic.end(), bytes.begin());
}

template <std::size_t n>
bool endsWith(std::span<const unsigned char> bytes, const std::array<unsigned char, n>& tail) {
    return bytes.size() >= n && std::equal(tail.begin(), tail.end(), bytes.end() - n);
}

unsigned char toLevel(float value) {
    if (std::isnan(value)) return 0;
    // Exact in double (a 24-bit significand times 255 needs 32 bits), so halves are
    // real halves: 0.5 -> 127.5 -> 128. std::lround rounds halves away from zero,
    // which for these non-negative values means up.
    double scaled = std::clamp(static_cast<double>(value), 0.0, 1.0) * 255.0;
    return static_cast<unsigned char>(std::lround(scaled));
}

// stb's reasons are terse and not always about the format at hand ("bad png sig" for a
// cut JPEG: stbi_info tries every decoder and keeps the last one's complaint), so they
// are quoted after our own words rather than standing alone.
std::string stbReason() {
    const char* reason = stbi_failure_reason();
    return std::string("corrupt or truncated (stb_image: ") +
           (reason != nullptr && *reason != '\0' ? reason : "no reason given") + ")";
}

struct StbFree {
    void operator()(void* pixels) const { stbi_image_free(pixels); }
};

// stb's interleaved layouts: 1 grey, 2 grey + alpha, 3 RGB, 4 RGBA.
template <typename Level>
void addChannels(Frame& frame, const Level* levels, int channelsInFile, float maxLevel) {
    const bool grey = channelsInFile <= 2;
    const bool alpha = channelsInFile == 2 || channelsInFile == 4;
    std::span<float> r = frame.addChannel("R");
    std::span<float> g = frame.addChannel("G");
    std::span<float> b = frame.addChannel("B");
    std::span<float> a = alpha ? frame.addChannel("A") : std::span<float>{};
    for (std::size_t i = 0; i < frame.pixelCount(); ++i) {
        const Level* pixel = levels + i * static_cast<std::size_t>(channelsInFile);
        r[i] = pixel[0] / maxLevel;
        g[i] = pixel[grey ? 0 : 1] / maxLevel;
        b[i] = pixel[grey ? 0 : 2] / maxLevel;
        if (alpha) a[i] = pixel[channelsInFile - 1] / maxLevel;
    }
}

// stb allocates what a PNG's headers claim before it reads the data behind the claims:
// a chunk's buffer at the chunk's stated length, and its inflate buffer from IHDR
// (height rows of a filter byte and the row's samples), growing it for streams that
// inflate beyond. So an 81-byte file made it allocate 654 MB (found by fuzz_image).
// Refused first: a chunk longer than what is left of the file (each chunk is a 4-byte
// big-endian length, a 4-byte type, the data and a 4-byte CRC), and pixel data, as
// IHDR (always the first chunk, at byte 8) describes it, that cannot come out of the
// file: deflate expands at most 1032:1 (zlib's documentation). Interlaced images have a
// little more filter data than this counts, so the bound stays safe.
void checkPngClaimsFit(const fs::path& path, std::span<const unsigned char> bytes) {
    auto uint32At = [&](std::size_t at) {
        return std::uint64_t{bytes[at]} << 24 | std::uint64_t{bytes[at + 1]} << 16 |
               std::uint64_t{bytes[at + 2]} << 8 | std::uint64_t{bytes[at + 3]};
    };
    for (std::size_t at = pngMagic.size(); at + 12 <= bytes.size();) {
        const std::uint64_t length = uint32At(at);
        if (length > bytes.size() - at - 12) {
            const std::string type(reinterpret_cast<const char*>(bytes.data() + at + 4), 4);
            throw ImageError(path, "cannot read PNG file: chunk " + type + " claims " +
                                       std::to_string(length) +
                                       " bytes, more than the file holds (truncated or corrupt)");
        }
        at += 12 + static_cast<std::size_t>(length);
    }
    if (bytes.size() < 8 + 8 + 13 || std::memcmp(bytes.data() + 12, "IHDR", 4) != 0) {
        throw ImageError(path, "cannot read PNG file: no IHDR chunk first");
    }
    const std::uint64_t width = uint32At(16), height = uint32At(20);
    const std::uint64_t bitDepth = bytes[24];
    std::uint64_t samples = 0;
    switch (bytes[25]) {  // the colour type
        case 0: samples = 1; break;  // grey
        case 2: samples = 3; break;  // RGB
        case 3: samples = 1; break;  // palette index
        case 4: samples = 2; break;  // grey, alpha
        case 6: samples = 4; break;  // RGBA
        default: throw ImageError(path, "cannot read PNG file: unknown colour type");
    }
    // Both below 2^31 per the PNG specification (stb checks that too), so no overflow.
    if (width == 0 || height == 0 || width > 0x7fffffff || height > 0x7fffffff) {
        throw ImageError(path, "cannot read PNG file: bad image size in IHDR");
    }
    const std::uint64_t rawBytes = height * (1 + (width * samples * bitDepth + 7) / 8);
    if (rawBytes / 1032 > bytes.size()) {
        throw ImageError(path, "cannot read PNG file: the header claims " + std::to_string(width) +
                                   "x" + std::to_string(height) + " pixels, more than a file of " +
                                   std::to_string(bytes.size()) +
                                   " bytes can hold (truncated or corrupt)");
    }
}

Frame decodeWithStb(const fs::path& path, std::span<const unsigned char> bytes,
                    const std::string& format) {
    if (bytes.size() > static_cast<std::size_t>(INT_MAX)) throw ImageError(path, "file too large");
    const int size = static_cast<int>(bytes.size());
    const std::string failure = "cannot read " + format + " file: ";

    // Size first, so that a header claiming a huge image is refused before stb
    // allocates for it.
    int width = 0, height = 0, channels = 0;
    if (!stbi_info_from_memory(bytes.data(), size, &width, &height, &channels)) {
        throw ImageError(path, failure + stbReason());
    }
    Frame frame = [&] {
        try {
            return Frame(width, height);
        } catch (const std::invalid_argument& tooLarge) {
            throw ImageError(path, tooLarge.what());
        }
    }();

    // stb's flip flag is global state; make sure row 0 stays the top on this thread.
    stbi_set_flip_vertically_on_load_thread(0);
    const bool sixteenBit = stbi_is_16_bit_from_memory(bytes.data(), size) != 0;
    int loadedWidth = 0, loadedHeight = 0;
    std::unique_ptr<void, StbFree> levels(
        sixteenBit ? static_cast<void*>(stbi_load_16_from_memory(bytes.data(), size, &loadedWidth,
                                                                 &loadedHeight, &channels, 0))
                   : static_cast<void*>(stbi_load_from_memory(bytes.data(), size, &loadedWidth,
                                                              &loadedHeight, &channels, 0)));
    if (!levels) throw ImageError(path, failure + stbReason());
    // The header was parsed twice (stbi_info, then the decoder); they must agree before
    // we index the pixels with the first answer.
    if (loadedWidth != width || loadedHeight != height) {
        throw ImageError(path, failure + "size changed between header and pixels");
    }
    if (sixteenBit) {
        addChannels(frame, static_cast<const stbi_us*>(levels.get()), channels, 65535.0f);
    } else {
        addChannels(frame, static_cast<const stbi_uc*>(levels.get()), channels, 255.0f);
    }
    return frame;
}

}  // namespace

void writePng(const Frame& frame, const fs::path& path) {
    for (const char* name : {"R", "G", "B"}) {
        if (!frame.hasChannel(name)) {
            std::ostringstream message;
            message << "cannot write PNG: no channel " << name << " in " << frame;
            throw ImageError(path, message.str());
        }
    }
    std::span<const float> r = frame.channel("R");
    std::span<const float> g = frame.channel("G");
    std::span<const float> b = frame.channel("B");
    std::vector<unsigned char> rgb(frame.pixelCount() * 3);
    for (std::size_t i = 0; i < frame.pixelCount(); ++i) {
        rgb[3 * i + 0] = toLevel(r[i]);
        rgb[3 * i + 1] = toLevel(g[i]);
        rgb[3 * i + 2] = toLevel(b[i]);
    }
    writePngRgb8(frame.width(), frame.height(), rgb, path);
}

namespace {

void checkRgb8(int width, int height, std::span<const std::uint8_t> rgb, const char* what) {
    // stb takes the row stride as an int: width * 3 must fit.
    if (width <= 0 || height <= 0 || width > INT_MAX / 3 ||
        rgb.size() != static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 3) {
        throw std::invalid_argument(std::string(what) + ": " + std::to_string(rgb.size()) + " levels for " +
                                    std::to_string(width) + "x" + std::to_string(height) + " RGB pixels");
    }
}

void appendBigEndian(std::vector<std::uint8_t>& out, std::uint32_t value) {
    for (int shift = 24; shift >= 0; shift -= 8) out.push_back(static_cast<std::uint8_t>(value >> shift));
}

// A PNG chunk: length, type, data, CRC-32 of type and data (PNG spec, section 5.3).
void appendChunk(std::vector<std::uint8_t>& out, const char (&type)[5], std::span<const std::uint8_t> data) {
    appendBigEndian(out, static_cast<std::uint32_t>(data.size()));
    const std::size_t start = out.size();
    out.insert(out.end(), type, type + 4);
    out.insert(out.end(), data.begin(), data.end());
    const uLong crc = crc32(0L, out.data() + start, static_cast<uInt>(out.size() - start));
    appendBigEndian(out, static_cast<std::uint32_t>(crc));
}

// The PNG filter of one byte (PNG spec, section 9.2): a the byte to the left (one pixel,
// 3 bytes, back), b the one above, c above-left; Paeth predicts whichever of a, b, c is
// nearest to a + b - c.
std::uint8_t predicted(int filter, int a, int b, int c) {
    switch (filter) {
        case 1: return static_cast<std::uint8_t>(a);
        case 2: return static_cast<std::uint8_t>(b);
        case 3: return static_cast<std::uint8_t>((a + b) / 2);
        case 4: {
            const int p = a + b - c, pa = std::abs(p - a), pb = std::abs(p - b), pc = std::abs(p - c);
            return static_cast<std::uint8_t>(pa <= pb && pa <= pc ? a : pb <= pc ? b : c);
        }
        default: return 0;
    }
}

}  // namespace

std::vector<std::uint8_t> encodePngRgb8(int width, int height, std::span<const std::uint8_t> rgb) {
    checkRgb8(width, height, rgb, "writePngRgb8");
    // Each row takes the filter whose output has the smallest sum of |signed byte|
    // (libpng's heuristic, stb's too), then zlib at level 9: about half the size of
    // stb's own deflate on renders and heat maps.
    const std::size_t stride = static_cast<std::size_t>(width) * 3;
    std::vector<std::uint8_t> filtered;
    filtered.reserve((stride + 1) * static_cast<std::size_t>(height));
    std::vector<std::uint8_t> candidate(stride), best(stride);
    for (int y = 0; y < height; ++y) {
        const std::uint8_t* row = rgb.data() + static_cast<std::size_t>(y) * stride;
        const std::uint8_t* above = y > 0 ? row - stride : nullptr;
        long bestCost = -1;
        int bestFilter = 0;
        for (int filter = 0; filter <= 4; ++filter) {
            long cost = 0;
            for (std::size_t i = 0; i < stride; ++i) {
                const int a = i >= 3 ? row[i - 3] : 0, b = above ? above[i] : 0, c = above && i >= 3 ? above[i - 3] : 0;
                candidate[i] = static_cast<std::uint8_t>(row[i] - predicted(filter, a, b, c));
                cost += std::abs(static_cast<int>(static_cast<std::int8_t>(candidate[i])));
            }
            if (bestCost < 0 || cost < bestCost) {
                bestCost = cost;
                bestFilter = filter;
                best.swap(candidate);
            }
        }
        filtered.push_back(static_cast<std::uint8_t>(bestFilter));
        filtered.insert(filtered.end(), best.begin(), best.end());
    }
    const std::vector<std::uint8_t> compressed = zlibCompress(filtered, 9);

    std::vector<std::uint8_t> png(pngMagic.begin(), pngMagic.end());
    std::vector<std::uint8_t> header;
    appendBigEndian(header, static_cast<std::uint32_t>(width));
    appendBigEndian(header, static_cast<std::uint32_t>(height));
    header.insert(header.end(), {8, 2, 0, 0, 0});  // 8 bits, truecolor, deflate, adaptive filters, no interlace
    appendChunk(png, "IHDR", header);
    appendChunk(png, "IDAT", compressed);
    appendChunk(png, "IEND", {});
    return png;
}

std::vector<std::uint8_t> encodeJpegRgb8(int width, int height, std::span<const std::uint8_t> rgb, int quality) {
    checkRgb8(width, height, rgb, "encodeJpegRgb8");
    if (quality < 1 || quality > 100) throw std::invalid_argument("encodeJpegRgb8: quality must be 1..100");
    std::vector<std::uint8_t> encoded;
    auto append = [](void* context, void* data, int size) {
        auto& bytes = *static_cast<std::vector<std::uint8_t>*>(context);
        const auto* first = static_cast<const std::uint8_t*>(data);
        bytes.insert(bytes.end(), first, first + size);
    };
    if (!stbi_write_jpg_to_func(append, &encoded, width, height, 3, rgb.data(), quality)) {
        throw std::runtime_error("cannot encode JPEG");
    }
    return encoded;
}

void writePngRgb8(int width, int height, std::span<const std::uint8_t> rgb, const fs::path& path) {
    // Encode to memory and write the bytes ourselves: stbi_write_png ignores what fwrite
    // and fclose return, so a full disk would go unnoticed.
    std::vector<std::uint8_t> encoded;
    try {
        encoded = encodePngRgb8(width, height, rgb);
    } catch (const std::runtime_error&) {
        throw ImageError(path, "cannot write PNG: encoding failed");
    }
    detail::writeAtomically(path, [&](std::ofstream& out, const fs::path&) {
        out.write(reinterpret_cast<const char*>(encoded.data()),
                  static_cast<std::streamsize>(encoded.size()));
    });
}

Frame readImage(const fs::path& path) {
    std::vector<unsigned char> head = detail::readFileBytes(path, pngMagic.size());
    if (hasExrMagic(head)) return readExr(path);
    const bool png = startsWith(head, pngMagic);
    if (!png && !startsWith(head, jpegMagic)) {
        throw ImageError(path, "unrecognized image format (expected OpenEXR, PNG or JPEG)");
    }
    std::vector<unsigned char> bytes = detail::readFileBytes(path);
    // stb decodes a PNG cut after its last pixel data without complaint, and for cuts
    // inside a chunk it blames a chunk type made of the zeros it reads past the end;
    // the fixed IEND chunk that ends every PNG tells truncation apart reliably.
    if (png && !endsWith(bytes, pngEnd)) {
        throw ImageError(path, "cannot read PNG file: truncated (no IEND chunk at the end)");
    }
    if (png) checkPngClaimsFit(path, bytes);
    return decodeWithStb(path, bytes, png ? "PNG" : "JPEG");
}

}  // namespace shadecheck::image
