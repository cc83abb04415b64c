// Reading and writing Frames as OpenEXR files.
#include "image/exr_io.h"

#include <algorithm>
#include <array>
#include <atomic>
#include <bit>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <limits>
#include <memory>
#include <new>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <system_error>
#include <thread>
#include <utility>
#include <vector>

#include <ImfChannelList.h>
#include <ImfFrameBuffer.h>
#include <ImfHeader.h>
#include <ImfInputFile.h>
#include <ImfOutputFile.h>
#include <ImfStdIO.h>
#include <ImfStringAttribute.h>
#include <libdeflate.h>
#include <openexr.h>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

#include "image/file_access.h"
#include "image/image_error.h"

namespace shadecheck::image {

namespace {

constexpr std::array<unsigned char, 4> exrMagic{0x76, 0x2f, 0x31, 0x01};

Imf::Compression toImf(ExrCompression compression) {
    switch (compression) {
        case ExrCompression::none: return Imf::NO_COMPRESSION;
        case ExrCompression::zip: return Imf::ZIP_COMPRESSION;
    }
    throw std::invalid_argument("unknown ExrCompression value");
}

Imf::Header headerFor(const Frame& frame, ExrCompression compression) {
    // Header(width, height) sets display window = data window = (0,0)-(w-1,h-1).
    Imf::Header header(frame.width(), frame.height());
    header.compression() = toImf(compression);
    for (const std::string& name : frame.channelNames()) {
        header.channels().insert(name, Imf::Channel(Imf::FLOAT));
    }
    // Throws (and we report) if a key clashes with a standard attribute of another
    // type, such as "compression".
    for (const auto& [key, value] : frame.metadata()) {
        header.insert(key, Imf::StringAttribute(value));
    }
    return header;
}

// The frame's size for a data window, or ImageError if it cannot be a Frame.
Frame frameFor(const Imath::Box2i& window, const std::filesystem::path& path) {
    // 64-bit so a hostile window such as (-2^31, 2^31-1) cannot overflow.
    std::int64_t width = std::int64_t{window.max.x} - window.min.x + 1;
    std::int64_t height = std::int64_t{window.max.y} - window.min.y + 1;
    if (width <= 0 || height <= 0 || width > Frame::maxSide || height > Frame::maxSide) {
        throw ImageError(path, "unsupported data window size " + std::to_string(width) + "x" +
                                   std::to_string(height));
    }
    try {
        return Frame(static_cast<int>(width), static_cast<int>(height));
    } catch (const std::invalid_argument& tooLarge) {
        throw ImageError(path, tooLarge.what());
    }
}

// OpenEXR's compression codes, the byte stored in the header; Imf::Compression and
// Core's exr_compression_t both use these values.
constexpr std::array<std::string_view, 10> compressionNames{
    "none", "RLE", "ZIPS", "ZIP", "PIZ", "PXR24", "B44", "B44A", "DWAA", "DWAB"};

// The largest factor by which a compression can expand its stored bytes, or 0 for one
// we do not read. Bounds of the formats themselves, not measurements:
//   RLE    a run of at most 128 bytes is stored in 2;
//   ZIP(S) deflate's own limit, 1032:1 (zlib's documentation);
//   PIZ    OpenEXR's Huffman coder stores a run of at most 256 16-bit symbols in no less
//          than 10 bits (symbol, run code, 8-bit count): 512 bytes in 1.25;
//   PXR24  deflate after 32-bit values shrink to 24 bits: 1032 * 4/3;
//   B44(A) a 4x4 block of HALF (32 bytes) in 14 bytes, or 3 when flat (B44A).
// DWAA and DWAB are lossy, and their expansion (deflate over run-length codes over a
// DCT) has no such bound: a header's claim could not be checked before allocating.
// A header that claims more pixel data than its file can hold is a lie we refuse before
// allocating anything: a 4 KiB file must not cost 3 GiB.
std::uint64_t maxExpansion(int compression) {
    switch (compression) {
        case 0: return 1;
        case 1: return 64;
        case 2:
        case 3: return 1032;
        case 4: return 410;
        case 5: return 1376;
        case 6: return 3;
        case 7: return 11;
        default: return 0;
    }
}

std::string byteCount(std::uint64_t bytes) {
    char text[32];
    if (bytes < 1024) {
        std::snprintf(text, sizeof text, "%llu bytes", static_cast<unsigned long long>(bytes));
    } else if (bytes < (std::uint64_t{1} << 20)) {
        std::snprintf(text, sizeof text, "%.1f KiB", static_cast<double>(bytes) / 1024.0);
    } else if (bytes < (std::uint64_t{1} << 30)) {
        std::snprintf(text, sizeof text, "%.1f MiB", static_cast<double>(bytes) / (1 << 20));
    } else {
        std::snprintf(text, sizeof text, "%.1f GiB", static_cast<double>(bytes) / (1 << 30));
    }
    return text;
}

// Throws ImageError unless we read the file's compression and the file is large enough
// to hold `storedBytes` of pixel data (width * height * the channels' sizes) under it.
// Both readers call this with their header's figures, before allocating.
void checkPixelDataFits(const std::filesystem::path& path, int compression,
                        std::uint64_t storedBytes) {
    const std::string_view name = compression >= 0 && compression < 10
                                      ? compressionNames[static_cast<std::size_t>(compression)]
                                      : std::string_view("unknown");
    const std::uint64_t expansion = maxExpansion(compression);
    if (expansion == 0) {
        throw ImageError(path, std::string(name) +
                                   " compression is not supported (lossy): save the file "
                                   "with ZIP, PIZ, RLE or no compression");
    }
    std::error_code error;
    const std::uintmax_t fileBytes = std::filesystem::file_size(path, error);
    if (error) throw ImageError(path, "cannot get the file's size: " + error.message());
    if (storedBytes / expansion > fileBytes) {
        throw ImageError(path, "the header claims " + byteCount(storedBytes) +
                                   " of pixel data, more than a file of " +
                                   byteCount(fileBytes) + " can hold with " +
                                   std::string(name) + " compression (truncated or corrupt)");
    }
}

// The value sizes of the attribute types OpenEXR's C++ library reads as fixed-size
// values, whatever size the header states (the file format's standard types).
std::optional<std::int64_t> fixedValueBytes(std::string_view type) {
    static constexpr std::pair<std::string_view, std::int64_t> sizes[] = {
        {"box2i", 16}, {"box2f", 16}, {"chromaticities", 32}, {"compression", 1},
        {"deepImageState", 1}, {"double", 8}, {"envmap", 1}, {"float", 4}, {"int", 4},
        {"keycode", 28}, {"lineOrder", 1}, {"m33f", 36}, {"m33d", 72}, {"m44f", 64},
        {"m44d", 128}, {"rational", 8}, {"tiledesc", 9}, {"timecode", 8}, {"v2i", 8},
        {"v2f", 8}, {"v2d", 16}, {"v3i", 12}, {"v3f", 12}, {"v3d", 24}};
    for (const auto& [name, bytes] : sizes) {
        if (name == type) return bytes;
    }
    return std::nullopt;
}

// OpenEXR 3.1's InputFile allocates a value at whatever size the header gives before
// reading it (an unknown type's bytes, a preview's pixels), so a 1 KiB file could ask
// for 1.6 GB (found by fuzz_image); and it reads the standard types as fixed-size values
// and channel lists up to their terminating 0, ignoring the stated size, so a header
// whose sizes lie is parsed out of step with them. This walks the headers as InputFile
// reads them and refuses any file where the two readings part: after the magic number
// and the version word, attributes `name\0 type\0 size value` (size a little-endian
// int32) until an empty name ends a header (a multi-part file, version bit 12, has
// several, and an empty header ends them); every stated size must be the size read,
// and every value must fit in the file. Throws ImageError otherwise.
void checkHeadersAreConsistent(const std::filesystem::path& path) {
    std::error_code error;
    const std::uintmax_t fileBytes = std::filesystem::file_size(path, error);
    if (error) throw ImageError(path, "cannot get the file's size: " + error.message());
    std::ifstream in(path, std::ios::binary);
    const auto truncated = [&] { return ImageError(path, "truncated file (the header is cut short)"); };
    auto readUint32 = [&] {
        unsigned char b[4];
        if (!in.read(reinterpret_cast<char*>(b), 4)) throw truncated();
        return std::uint32_t{b[0]} | std::uint32_t{b[1]} << 8 | std::uint32_t{b[2]} << 16 |
               std::uint32_t{b[3]} << 24;
    };
    // A name: at most 255 bytes and a terminating 0.
    auto readName = [&] {
        std::string text;
        for (int c = in.get(); c != 0; c = in.get()) {
            if (c == std::ifstream::traits_type::eof()) throw truncated();
            if (text.size() == 255) throw ImageError(path, "corrupt header (a name of over 255 bytes)");
            text.push_back(static_cast<char>(c));
        }
        return text;
    };
    in.seekg(4);
    const bool multipart = (readUint32() & 0x1000) != 0;
    bool headerStart = true;
    for (;;) {
        const std::string name = readName();
        if (name.empty()) {
            if (!multipart || headerStart) return;  // the last header ended
            headerStart = true;                   // another header begins
            continue;
        }
        headerStart = false;
        const std::string type = readName();
        const auto stated = static_cast<std::int64_t>(static_cast<std::int32_t>(readUint32()));
        const auto start = static_cast<std::int64_t>(in.tellg());
        const std::int64_t left = static_cast<std::int64_t>(fileBytes) - start;
        std::int64_t read = stated;  // what InputFile reads for the value
        if (std::optional<std::int64_t> fixed = fixedValueBytes(type)) {
            read = *fixed;
        } else if (type == "chlist") {  // channels `name\0` + 16 bytes, then a 0
            read = 1;
            for (std::string channel = readName(); !channel.empty(); channel = readName()) {
                read += static_cast<std::int64_t>(channel.size()) + 1 + 16;
                if (read > left) break;
                in.seekg(16, std::ios::cur);
            }
        } else if (type == "preview") {  // width, height, then 4 bytes a pixel
            const std::uint64_t width = readUint32(), height = readUint32();
            read = width * height <= static_cast<std::uint64_t>(left) / 4
                       ? 8 + static_cast<std::int64_t>(width * height * 4)
                       : std::numeric_limits<std::int64_t>::max();
        }
        if (stated < 0 || read != stated || stated > left) {
            throw ImageError(path, "corrupt header: attribute " + name + " (" + type +
                                       ") states " + std::to_string(stated) +
                                       " bytes, which " +
                                       (read != stated ? "its value does not have"
                                                       : "the file does not hold"));
        }
        in.seekg(start + stated);
    }
}

// width * height * the sum of the channels' stored sizes, in 64 bits (at most
// 2^28 pixels times a few thousand bytes: no overflow for any header Frame accepts).
std::uint64_t storedPixelBytes(const Frame& frame, std::uint64_t bytesPerPixel) {
    return static_cast<std::uint64_t>(frame.width()) * static_cast<std::uint64_t>(frame.height()) *
           bytesPerPixel;
}

// The whole first part through OpenEXR's C++ InputFile: any part type the library reads
// (scanline or tiled), any compression, with its own error messages. The fallback of
// readWithCore, which takes the common case faster and, before this runs, has checked
// the header's claims against the file (checkPixelDataFits).
Frame readWithInputFile(const std::filesystem::path& path) {
    Imf::InputFile file(path.c_str());
    const Imf::Header& header = file.header();
    const Imath::Box2i& window = header.dataWindow();
    Frame frame = frameFor(window, path);

    Imf::FrameBuffer buffer;
    for (auto it = header.channels().begin(); it != header.channels().end(); ++it) {
        if (it.channel().xSampling != 1 || it.channel().ySampling != 1) {
            throw ImageError(path, std::string("channel ") + it.name() +
                                       " is subsampled, which is not supported");
        }
        std::span<float> pixels = frame.addChannel(it.name());
        // Slice::Make offsets the base pointer by the window's origin, so that
        // OpenEXR's absolute pixel (min.x, min.y) lands on our pixels[0]. Asking
        // for FLOAT makes OpenEXR convert HALF and UINT channels as it reads.
        buffer.insert(it.name(), Imf::Slice::Make(Imf::FLOAT, pixels.data(), window));
    }
    for (auto it = header.begin(); it != header.end(); ++it) {
        // "type" says what kind of part this is (scanline, tiled, deep) in multi-part
        // files; it describes the file, not the image, and would mislead writeExr.
        if (std::string_view(it.name()) == "type") continue;
        if (const auto* text = dynamic_cast<const Imf::StringAttribute*>(&it.attribute())) {
            frame.metadata()[it.name()] = text->value();
        }
    }
    if (!file.isComplete()) throw ImageError(path, "truncated file (pixel data is missing)");
    file.setFrameBuffer(buffer);
    file.readPixels(window.min.y, window.max.y);
    return frame;
}

// --- The fast path: OpenEXRCore ------------------------------------------------------
//
// Why a second reader: InputFile (OpenEXR 3.1) moves every value from its line buffer
// into the frame buffer one byte at a time (ImfMisc's copyIntoFrameBuffer), which made
// an uncompressed 3840x2160 RGB file take 300 ms to read here against 65 ms through
// OpenEXRCore, the C library shipped with OpenEXR 3.1 that later versions build
// InputFile on. Core decodes a chunk (1 scanline for NONE, 16 for ZIP) straight into
// the planes, and its chunks are independent, so several threads decode one file. The
// bits cannot depend on the thread count: each chunk is decoded by exactly one thread
// into rows no other chunk touches.
//
// Core takes only what it is tested on (tests/test_exr_io.cpp): the first part being a
// flat scanline image, compressed losslessly. Anything else, and any error Core reports
// while decoding (a truncated or corrupt chunk), goes to readWithInputFile, so that the
// C++ library stays the judge of odd pixel data and its messages stay as they were. The
// headers are Core's to judge (CoreFile): a file they are wrong in is refused.

// Core reports errors through this callback as well as by return code. While the file
// is opened, the message is kept (not printed, Core's default): when the headers are bad
// it becomes ours. Later ones, from chunks decoded on several threads at once, are
// dropped: they only mean "read with InputFile instead".
struct CoreMessage {
    std::atomic<bool> keeping{true};
    std::string text;
};

void keepCoreMessage(exr_const_context_t context, exr_result_t, const char* message) {
    void* userData = nullptr;
    if (exr_get_user_data(context, &userData) != EXR_ERR_SUCCESS || userData == nullptr) return;
    auto& kept = *static_cast<CoreMessage*>(userData);
    if (kept.keeping && message != nullptr) kept.text = message;
}

// Owns an open Core read context. Opening parses and checks the headers; a file whose
// headers Core refuses is refused, with its message.
class CoreFile {
public:
    explicit CoreFile(const std::filesystem::path& path) {
        exr_context_initializer_t init = EXR_DEFAULT_CONTEXT_INITIALIZER;
        init.error_handler_fn = &keepCoreMessage;
        init.user_data = &message;
        const exr_result_t opened = exr_start_read(&context, path.c_str(), &init);
        message.keeping = false;  // before any decoding thread starts
        if (opened != EXR_ERR_SUCCESS) {
            exr_finish(&context);  // harmless when start_read left nothing
            throw ImageError(path, "cannot read OpenEXR file: " +
                                       (message.text.empty() ? std::string("corrupt header")
                                                             : message.text));
        }
    }
    ~CoreFile() { exr_finish(&context); }
    CoreFile(const CoreFile&) = delete;
    CoreFile& operator=(const CoreFile&) = delete;

    exr_const_context_t get() const { return context; }

private:
    CoreMessage message;  // before context: Core may call back until exr_finish
    exr_context_t context = nullptr;
};

// ZIP and ZIPS chunks, undone as OpenEXRCore undoes them (inflate of the zlib stream,
// then OpenEXR's byte predictor, then the interleave of the two halves; ImfZip.cpp and
// Core's internal_zip.c). The inflate is libdeflate's, which decodes a whole buffer at
// 2-3 times zlib's speed (inflate dominated a 4K ZIP comparison); the bytes are the
// same, as for any correct inflate, and the tests hold the frames to OpenEXR's own
// InputFile bit for bit. Ours because of the predictor: Core runs it one byte at a time
// through a loop-carried dependency, about 2 cycles a byte, 100 ms of a 4K RGB float
// frame here; as a running sum 16 bytes at a time it takes a fifth of that. The bytes
// are the same: integer arithmetic modulo 256.
//
// The predictor stored each byte as b[i] - b[i-1] + 128 (mod 256); undoing it is
// b[i] = b[i-1] + s[i] - 128 = b[i-1] + (s[i] ^ 0x80), a prefix sum of s[i] ^ 0x80 from
// b[0] = s[0].
void undoZipPredictor(std::uint8_t* bytes, std::size_t count) {
    if (count < 2) return;
    std::size_t i = 1;
#if defined(__SSE2__)
    __m128i carry = _mm_set1_epi8(static_cast<char>(bytes[0]));  // b[i-1], in every lane
    const __m128i flip = _mm_set1_epi8(static_cast<char>(0x80));
    for (; i + 16 <= count; i += 16) {
        auto* at = reinterpret_cast<__m128i*>(bytes + i);
        __m128i x = _mm_xor_si128(_mm_loadu_si128(at), flip);
        // Prefix sum within the 16 lanes in four shifted adds (Hillis-Steele).
        x = _mm_add_epi8(x, _mm_slli_si128(x, 1));
        x = _mm_add_epi8(x, _mm_slli_si128(x, 2));
        x = _mm_add_epi8(x, _mm_slli_si128(x, 4));
        x = _mm_add_epi8(x, _mm_slli_si128(x, 8));
        x = _mm_add_epi8(x, carry);
        _mm_storeu_si128(at, x);
        // Lane 15 into every lane, with SSE2 only: bytes 8..15 doubled into 16-bit lanes,
        // the top 16-bit lane copied over the upper four, the top 32-bit lane over all.
        __m128i top = _mm_shufflehi_epi16(_mm_unpackhi_epi8(x, x), 0xFF);
        carry = _mm_shuffle_epi32(top, 0xFF);
    }
#endif
    for (; i < count; ++i) bytes[i] = static_cast<std::uint8_t>(bytes[i - 1] + bytes[i] - 128);
}

// out[2k] = first[k], out[2k+1] = second[k] for k < pairs: the ZIP interleave.
void interleavePairs(std::uint8_t* out, const std::uint8_t* first, const std::uint8_t* second,
                     std::size_t pairs) {
    for (std::size_t k = 0; k < pairs; ++k) {
        out[2 * k] = first[k];
        out[2 * k + 1] = second[k];
    }
}

// Where undoZip puts a chunk's bytes: into Core's unpacked buffer, for Core to unpack
// into the planes, or (direct) into the planes themselves. Direct is for files whose
// channels are all FLOAT, read on a little-endian machine: a chunk's bytes are then
// exactly our floats, row by row and channel by channel, and writing them in place
// saves Core's copy (about 20 ms of CPU per 4K RGB file here).
struct FreeDecompressor {
    void operator()(libdeflate_decompressor* d) const { libdeflate_free_decompressor(d); }
};

struct ZipTarget {
    std::vector<std::uint8_t> scratch;  // the inflated chunk
    std::unique_ptr<libdeflate_decompressor, FreeDecompressor> inflater;  // made at the first chunk
    bool direct = false;
    std::span<float* const> planes;     // direct only, like the fields below
    std::size_t width = 0;
    std::size_t firstRow = 0;           // the chunk's first row in the frame
};

// Core's decompress_fn contract: packed_buffer holds the chunk as read, unpacked_buffer
// (the same buffer when the writer stored the chunk uncompressed, which it does when
// compression would not make it smaller) receives unpacked_size bytes. The pipeline's
// user data is the thread's ZipTarget.
exr_result_t undoZip(exr_decode_pipeline_t* pipeline) {
    const std::size_t packed = pipeline->chunk.packed_size;
    const std::size_t unpacked = pipeline->chunk.unpacked_size;
    auto* in = static_cast<const std::uint8_t*>(pipeline->packed_buffer);
    auto* out = static_cast<std::uint8_t*>(pipeline->unpacked_buffer);
    auto& target = *static_cast<ZipTarget*>(pipeline->decoding_user_data);
    if (packed == 0 || in == nullptr || (!target.direct && out == nullptr)) {
        return EXR_ERR_INVALID_ARGUMENT;
    }
    // Direct: the chunk is `lines` rows of every channel in turn; segment s is row
    // s / channels of channel s % channels.
    const std::size_t channels = target.planes.size();
    const std::size_t rowBytes = target.width * sizeof(float);
    const std::size_t segments = target.direct && rowBytes > 0 ? unpacked / rowBytes : 0;
    const std::size_t lines = static_cast<std::size_t>(pipeline->chunk.height);
    if (target.direct && (rowBytes == 0 || channels == 0 || unpacked % rowBytes != 0 ||
                          segments != channels * lines)) {
        return EXR_ERR_CORRUPT_CHUNK;
    }
    auto segmentStart = [&](std::size_t s) {
        float* row = target.planes[s % channels] + (target.firstRow + s / channels) * target.width;
        return reinterpret_cast<std::uint8_t*>(row);
    };
    if (packed == unpacked) {  // stored as is
        if (!target.direct) {
            if (out != in) std::memcpy(out, in, unpacked);
        } else {
            for (std::size_t s = 0; s < segments; ++s) {
                std::memcpy(segmentStart(s), in + s * rowBytes, rowBytes);
            }
        }
        return EXR_ERR_SUCCESS;
    }
    std::vector<std::uint8_t>& scratch = target.scratch;
    try {
        if (scratch.size() < unpacked) scratch.resize(unpacked);
    } catch (const std::bad_alloc&) {
        return EXR_ERR_OUT_OF_MEMORY;  // no exception may cross Core's C frames
    }
    if (!target.inflater) target.inflater.reset(libdeflate_alloc_decompressor());
    if (!target.inflater) return EXR_ERR_OUT_OF_MEMORY;
    std::size_t size = 0;
    const libdeflate_result status =
        libdeflate_zlib_decompress(target.inflater.get(), in, packed, scratch.data(), unpacked, &size);
    if (status != LIBDEFLATE_SUCCESS || size != unpacked) return EXR_ERR_CORRUPT_CHUNK;
    undoZipPredictor(scratch.data(), unpacked);
    // The first half holds the even bytes, the second the odd ones; with an odd count
    // the first half has the extra (last) byte.
    const std::uint8_t* first = scratch.data();
    const std::uint8_t* second = scratch.data() + (unpacked + 1) / 2;
    if (!target.direct) {
        interleavePairs(out, first, second, unpacked / 2);
        if (unpacked % 2 == 1) out[unpacked - 1] = first[unpacked / 2];
        return EXR_ERR_SUCCESS;
    }
    // Rows are a whole number of floats, so every segment starts on an even byte.
    for (std::size_t s = 0; s < segments; ++s) {
        const std::size_t half = s * rowBytes / 2;
        interleavePairs(segmentStart(s), first + half, second + half, rowBytes / 2);
    }
    return EXR_ERR_SUCCESS;
}

// Decodes chunks of part 0 into the planes, one pipeline (buffers reused from chunk to
// chunk) per thread. Returns false on any error.
class ChunkDecoder {
public:
    ChunkDecoder(exr_const_context_t context, const exr_attr_box2i_t& window,
                 exr_compression_t compression, std::span<float* const> planes)
        : context(context), window(window), compression(compression), planes(planes) {}
    ~ChunkDecoder() {
        if (initialized) exr_decoding_destroy(context, &pipeline);
    }
    ChunkDecoder(const ChunkDecoder&) = delete;
    ChunkDecoder& operator=(const ChunkDecoder&) = delete;

    // The chunk of `lines` scanlines that starts at scanline y (absolute, as in the file;
    // fewer at the bottom of the window).
    bool decode(int y, int lines) {
        exr_chunk_info_t chunk;
        if (exr_read_scanline_chunk_info(context, 0, y, &chunk) != EXR_ERR_SUCCESS) return false;
        // Core computes these from the header, but a chunk outside the window would
        // write outside the planes, and chunks that did not tile the window would leave
        // pixels unwritten, so that is checked, not assumed.
        const std::int64_t width = std::int64_t{window.max.x} - window.min.x + 1;
        const std::int64_t height =
            std::min<std::int64_t>(lines, std::int64_t{window.max.y} - y + 1);
        if (chunk.start_x != window.min.x || chunk.width != width || chunk.start_y != y ||
            chunk.height != height) {
            return false;
        }
        // Core passes an empty chunk on to unpacking, which would then copy whatever its
        // buffer held: a file that has one is left to InputFile.
        if (chunk.packed_size == 0 || chunk.unpacked_size == 0) return false;
        exr_result_t status = initialized ? exr_decoding_update(context, 0, &chunk, &pipeline)
                                          : exr_decoding_initialize(context, 0, &chunk, &pipeline);
        initialized = true;  // destroy is needed after a failed initialize too
        if (status != EXR_ERR_SUCCESS) return false;
        if (pipeline.channel_count != static_cast<int>(planes.size())) return false;
        const std::size_t firstRow = static_cast<std::size_t>(chunk.start_y - window.min.y);
        for (int c = 0; c < pipeline.channel_count; ++c) {
            exr_coding_channel_info_t& channel = pipeline.channels[c];
            // Planar float: Core converts HALF and UINT channels to float on the way.
            float* firstPixel = planes[c] + firstRow * static_cast<std::size_t>(width);
            channel.decode_to_ptr = reinterpret_cast<std::uint8_t*>(firstPixel);
            channel.user_bytes_per_element = sizeof(float);
            channel.user_data_type = EXR_PIXEL_FLOAT;
            channel.user_pixel_stride = sizeof(float);
            channel.user_line_stride = static_cast<std::int32_t>(width * sizeof(float));
        }
        // Chosen again per chunk: cheap, and the choice may depend on the chunk's size.
        if (exr_decoding_choose_default_routines(context, 0, &pipeline) != EXR_ERR_SUCCESS) {
            return false;
        }
        if (pipeline.decompress_fn != nullptr &&
            (compression == EXR_COMPRESSION_ZIP || compression == EXR_COMPRESSION_ZIPS)) {
            bool allFloat = std::endian::native == std::endian::little;
            for (int c = 0; c < pipeline.channel_count; ++c) {
                allFloat = allFloat && pipeline.channels[c].data_type == EXR_PIXEL_FLOAT &&
                           pipeline.channels[c].bytes_per_element == sizeof(float);
            }
            zip.direct = allFloat;
            zip.planes = planes;
            zip.width = static_cast<std::size_t>(width);
            zip.firstRow = firstRow;
            pipeline.decompress_fn = &undoZip;
            pipeline.decoding_user_data = &zip;
            if (zip.direct) pipeline.unpack_and_convert_fn = nullptr;  // undoZip did it
        }
        return exr_decoding_run(context, 0, &pipeline) == EXR_ERR_SUCCESS;
    }

private:
    exr_const_context_t context;
    exr_attr_box2i_t window;
    exr_compression_t compression;
    std::span<float* const> planes;
    exr_decode_pipeline_t pipeline{};  // all zero, as EXR_DECODE_PIPELINE_INITIALIZER
    bool initialized = false;
    ZipTarget zip;  // undoZip's
};

bool coreTakes(exr_const_context_t context, exr_compression_t compression) {
    exr_storage_t storage;
    if (exr_get_storage(context, 0, &storage) != EXR_ERR_SUCCESS) return false;
    switch (compression) {
        case EXR_COMPRESSION_NONE:
        case EXR_COMPRESSION_RLE:
        case EXR_COMPRESSION_ZIPS:
        case EXR_COMPRESSION_ZIP:
        case EXR_COMPRESSION_PIZ: return storage == EXR_STORAGE_SCANLINE;
        default: return false;
    }
}

// The frame, or nullopt for "let InputFile read it". Throws ImageError only for what
// InputFile would refuse too: a subsampled channel, a data window we cannot hold.
std::optional<Frame> readWithCore(const std::filesystem::path& path, unsigned threads) {
    CoreFile file(path);
    exr_const_context_t context = file.get();
    exr_compression_t compression;
    exr_attr_box2i_t window;
    const exr_attr_chlist_t* channels = nullptr;
    if (exr_get_compression(context, 0, &compression) != EXR_ERR_SUCCESS ||
        exr_get_data_window(context, 0, &window) != EXR_ERR_SUCCESS ||
        exr_get_channels(context, 0, &channels) != EXR_ERR_SUCCESS || channels == nullptr) {
        throw ImageError(path, "cannot read OpenEXR file: the first part has no compression, "
                               "data window or channel list");
    }
    Frame frame = frameFor(Imath::Box2i({window.min.x, window.min.y}, {window.max.x, window.max.y}),
                           path);
    // For every file, before either reader allocates: InputFile's compressors size their
    // buffers from the header too (a PIZ one asked for 369 MB from an 836-byte file).
    std::uint64_t bytesPerPixel = 0;
    for (int c = 0; c < channels->num_channels; ++c) {
        bytesPerPixel += channels->entries[c].pixel_type == EXR_PIXEL_HALF ? 2 : 4;
    }
    checkPixelDataFits(path, static_cast<int>(compression), storedPixelBytes(frame, bytesPerPixel));
    if (!coreTakes(context, compression)) return std::nullopt;

    std::int32_t chunks = 0;
    std::int32_t linesPerChunk = 0;
    if (exr_get_chunk_count(context, 0, &chunks) != EXR_ERR_SUCCESS ||
        exr_get_scanlines_per_chunk(context, 0, &linesPerChunk) != EXR_ERR_SUCCESS ||
        chunks < 1 || linesPerChunk < 1) {
        return std::nullopt;
    }
    // The chunks must tile the window, every row in exactly one (see decode).
    if (chunks != (std::int64_t{frame.height()} + linesPerChunk - 1) / linesPerChunk) {
        return std::nullopt;
    }
    // Channels in the file's order, which is Core's decoding order too.
    std::vector<float*> planes;
    for (int c = 0; c < channels->num_channels; ++c) {
        const exr_attr_chlist_entry_t& channel = channels->entries[c];
        std::string name(channel.name.str, static_cast<std::size_t>(channel.name.length));
        if (channel.x_sampling != 1 || channel.y_sampling != 1) {
            throw ImageError(path, "channel " + name + " is subsampled, which is not supported");
        }
        // Unfilled: the chunks below write every pixel (decode checks that they tile the
        // window), and on any failure the frame is dropped unread.
        planes.push_back(frame.addChannelForOverwrite(std::move(name)).data());
    }

    // Chunks are handed out one at a time, so a thread slowed by the machine's other
    // work takes fewer; which thread decodes a chunk does not change its bits.
    std::atomic<std::int32_t> next{0};
    std::atomic<bool> failed{false};
    auto work = [&] {
        ChunkDecoder decoder(context, window, compression, planes);
        for (std::int32_t k = next++; k < chunks && !failed; k = next++) {
            // In 64 bits: a hostile window near 2^31 must not overflow.
            const std::int64_t y = std::int64_t{window.min.y} + std::int64_t{k} * linesPerChunk;
            if (y > window.max.y || !decoder.decode(static_cast<int>(y), linesPerChunk)) {
                failed = true;
            }
        }
    };
    const unsigned workers =
        std::min<unsigned>(std::max(threads, 1u), static_cast<unsigned>(chunks));
    {
        std::vector<std::jthread> helpers;
        for (unsigned t = 1; t < workers; ++t) {
            try {
                helpers.emplace_back(work);
            } catch (const std::system_error&) {
                break;  // no more threads to be had: the ones running share the chunks
            }
        }
        work();
    }  // joined here
    if (failed) return std::nullopt;

    std::int32_t attributes = 0;
    if (exr_get_attribute_count(context, 0, &attributes) != EXR_ERR_SUCCESS) return std::nullopt;
    for (std::int32_t i = 0; i < attributes; ++i) {
        const exr_attribute_t* attribute = nullptr;
        if (exr_get_attribute_by_index(context, 0, EXR_ATTR_LIST_FILE_ORDER, i, &attribute) !=
                EXR_ERR_SUCCESS ||
            attribute == nullptr) {
            return std::nullopt;
        }
        // As in readWithInputFile: string attributes only, and not the part's "type".
        if (attribute->type != EXR_ATTR_STRING || std::string_view(attribute->name) == "type") {
            continue;
        }
        const exr_attr_string_t* text = attribute->string;
        frame.metadata()[attribute->name] =
            text->length > 0 ? std::string(text->str, static_cast<std::size_t>(text->length))
                             : std::string();
    }
    return frame;
}

unsigned defaultThreads() { return std::max(std::thread::hardware_concurrency(), 1u); }

}  // namespace

bool hasExrMagic(std::span<const unsigned char> bytes) {
    return bytes.size() >= exrMagic.size() &&
           std::equal(exrMagic.begin(), exrMagic.end(), bytes.begin());
}

void writeExr(const Frame& frame, const std::filesystem::path& path, ExrCompression compression) {
    // OpenEXR refuses an empty channel list too, but with the temporary's name in its message.
    if (frame.channelNames().empty()) {
        throw ImageError(path, "cannot write OpenEXR file: frame has no channels");
    }
    detail::writeAtomically(path, [&](std::ofstream& out, const std::filesystem::path& temp) {
        Imf::Header header = headerFor(frame, compression);
        Imf::FrameBuffer buffer;
        const std::size_t rowBytes = sizeof(float) * static_cast<std::size_t>(frame.width());
        for (const std::string& name : frame.channelNames()) {
            // OpenEXR only reads through the pointer when writing; the cast is its API.
            char* base = reinterpret_cast<char*>(const_cast<float*>(frame.channel(name).data()));
            buffer.insert(name, Imf::Slice(Imf::FLOAT, base, sizeof(float), rowBytes));
        }
        Imf::StdOFStream stream(out, temp.c_str());
        {
            Imf::OutputFile file(stream, header);
            file.setFrameBuffer(buffer);
            file.writePixels(frame.height());
        }
        // OutputFile's destructor writes the line offset table and swallows errors;
        // they stay visible in out's state, which writeAtomically checks after close.
    });
}

Frame readExr(const std::filesystem::path& path) { return readExr(path, defaultThreads()); }

Frame readExr(const std::filesystem::path& path, unsigned threads) {
    std::vector<unsigned char> head = detail::readFileBytes(path, exrMagic.size());
    if (!hasExrMagic(head)) throw ImageError(path, "not an OpenEXR file (bad magic number)");
    checkHeadersAreConsistent(path);
    try {
        if (std::optional<Frame> frame = readWithCore(path, threads)) return std::move(*frame);
        return readWithInputFile(path);
    } catch (const ImageError&) {
        throw;
    } catch (const std::exception& failure) {
        throw ImageError(path, std::string("cannot read OpenEXR file: ") + failure.what());
    }
}

}  // namespace shadecheck::image
