// Tests of writeExr/readExr: bit-exact round trips, foreign files, errors and atomic writes.
#include "image/exr_io.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <string>
#include <vector>

#include <unistd.h>

#include <half.h>
#include <ImfChannelList.h>
#include <ImfFrameBuffer.h>
#include <ImfHeader.h>
#include <ImfInputFile.h>
#include <ImfMultiPartOutputFile.h>
#include <ImfOutputPart.h>
#include <ImfPartType.h>
#include <ImfOutputFile.h>
#include <ImfTiledOutputFile.h>
#include <gtest/gtest.h>

#include "support/image_errors.h"

#include "image/image_error.h"

namespace shadecheck::image {
namespace {

namespace fs = std::filesystem;
using Names = std::vector<std::string>;

// A fresh folder per test under the system temp directory, removed afterwards.
class ExrIo : public testing::Test {
protected:
    void SetUp() override {
        // Parameterized tests are named like "Case/0": the '/' must not nest folders.
        std::string test = testing::UnitTest::GetInstance()->current_test_info()->name();
        std::replace(test.begin(), test.end(), '/', '_');
        dir = fs::temp_directory_path() /
              ("shadecheck_test_exr_io_" + std::to_string(::getpid()) + "_" + test);
        fs::remove_all(dir);
        fs::create_directories(dir);
    }
    void TearDown() override { fs::remove_all(dir); }

    // Every entry left in dir, by file name.
    Names entries() const {
        Names names;
        for (const auto& entry : fs::directory_iterator(dir)) {
            names.push_back(entry.path().filename().string());
        }
        std::sort(names.begin(), names.end());
        return names;
    }

    fs::path dir;
};

std::vector<char> bytesOf(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

void writeBytes(const fs::path& path, const std::vector<char>& bytes) {
    std::ofstream out(path, std::ios::binary);
    out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
}

float fromBits(std::uint32_t bits) { return std::bit_cast<float>(bits); }

// Values a lossy or converting path would change: signed zeros, denormals, huge and
// negative values, infinities and NaNs with payloads (quiet, signalling, negative).
const std::vector<float> specialValues{
    0.0f, -0.0f, std::numeric_limits<float>::denorm_min(), -1e-40f, 1e30f, -1.0f, 1.0f / 3.0f,
    std::numeric_limits<float>::max(), std::numeric_limits<float>::lowest(),
    std::numeric_limits<float>::infinity(), -std::numeric_limits<float>::infinity(),
    fromBits(0x7fc12345u), fromBits(0x7f800001u), fromBits(0xffc00001u)};

// A frame whose channels start with specialValues and go on with arbitrary bit
// patterns from a fixed linear congruential sequence, so every bit of every sample
// is exercised; 37 rows span several of ZIP's 16-row blocks.
Frame patternFrame() {
    Frame frame(23, 37);
    frame.addChannel("R");
    for (const char* name : {"G", "B", "A", "N.X", "N.Y", "N.Z", "P.Z", "specular.R",
                             "diffuse.indirect.G", "primID", "objectID"}) {
        frame.addChannel(name);
    }
    std::uint32_t state = 12345;
    for (const std::string& name : frame.channelNames()) {
        std::span<float> values = frame.channel(name);
        for (std::size_t i = 0; i < values.size(); ++i) {
            state = state * 1664525u + 1013904223u;
            values[i] = i < specialValues.size() ? specialValues[i] : fromBits(state);
        }
    }
    return frame;
}

void expectBitExact(const Frame& expected, const Frame& actual) {
    ASSERT_EQ(actual.width(), expected.width());
    ASSERT_EQ(actual.height(), expected.height());
    ASSERT_EQ(actual.channelNames().size(), expected.channelNames().size()) << actual;
    for (const std::string& name : expected.channelNames()) {
        ASSERT_TRUE(actual.hasChannel(name)) << name << " missing from " << actual;
        std::span<const float> want = expected.channel(name);
        std::span<const float> got = actual.channel(name);
        for (std::size_t i = 0; i < want.size(); ++i) {
            ASSERT_EQ(std::bit_cast<std::uint32_t>(got[i]), std::bit_cast<std::uint32_t>(want[i]))
                << "channel " << name << ", sample " << i;
        }
    }
}

using shadecheck::test_support::expectNamesPath;
using shadecheck::test_support::imageErrorOf;

class ExrRoundTrip : public ExrIo, public testing::WithParamInterface<ExrCompression> {};

TEST_P(ExrRoundTrip, IsBitExactForEveryChannel) {
    Frame frame = patternFrame();
    fs::path path = dir / "pattern.exr";
    writeExr(frame, path, GetParam());
    Frame back = readExr(path);
    expectBitExact(frame, back);
    EXPECT_EQ(back.layers(), (Names{"N", "P", "diffuse.indirect", "specular"}));
    EXPECT_EQ(entries(), Names{"pattern.exr"});  // no temporary left beside it
}

TEST_P(ExrRoundTrip, KeepsMetadata) {
    Frame frame(2, 3);
    frame.addChannel("R", 0.5f);
    frame.metadata() = {{"effects", "shadows attenuation spot"},
                        {"scene", "scenes/catalog/teapot.test"},
                        {"note", "two\nlines, ünïcode"},
                        {"empty", ""}};
    fs::path path = dir / "meta.exr";
    writeExr(frame, path, GetParam());
    EXPECT_EQ(readExr(path).metadata(), frame.metadata());
}

INSTANTIATE_TEST_SUITE_P(Compressions, ExrRoundTrip,
                         testing::Values(ExrCompression::none, ExrCompression::zip));

TEST_F(ExrIo, ZipIsSmallerThanNoneForSmoothData) {
    // Guards against the compression argument being ignored.
    Frame frame(64, 64);
    frame.addChannel("R", 0.5f);
    writeExr(frame, dir / "none.exr", ExrCompression::none);
    writeExr(frame, dir / "zip.exr", ExrCompression::zip);
    EXPECT_LT(fs::file_size(dir / "zip.exr") * 4, fs::file_size(dir / "none.exr"));
}

TEST_F(ExrIo, ChannelsComeBackSortedByName) {
    Frame frame(1, 1);
    for (const char* name : {"R", "G", "B", "A", "N.X"}) frame.addChannel(name);
    writeExr(frame, dir / "order.exr");
    EXPECT_EQ(readExr(dir / "order.exr").channelNames(), (Names{"A", "B", "G", "N.X", "R"}));
}

TEST_F(ExrIo, OverwritesAnExistingFile) {
    Frame first(1, 1);
    first.addChannel("R", 1.0f);
    Frame second(2, 1);
    second.addChannel("G", 2.0f);
    writeExr(first, dir / "out.exr");
    writeExr(second, dir / "out.exr");
    expectBitExact(second, readExr(dir / "out.exr"));
    EXPECT_EQ(entries(), Names{"out.exr"});
}

// A file written with OpenEXR directly, as another renderer would: HALF and UINT
// channels and a data window that does not start at (0, 0).
TEST_F(ExrIo, ReadsHalfAndUintChannelsAndAnOffsetDataWindow) {
    const int width = 4, height = 3, x0 = 10, y0 = -20;
    Imf::Header header(100, 100);
    header.dataWindow() = Imath::Box2i({x0, y0}, {x0 + width - 1, y0 + height - 1});
    header.channels().insert("Y", Imf::Channel(Imf::HALF));
    header.channels().insert("primID", Imf::Channel(Imf::UINT));

    std::vector<half> luminance(width * height);
    std::vector<std::uint32_t> ids(width * height);
    for (int i = 0; i < width * height; ++i) {
        luminance[i] = half(0.1f * static_cast<float>(i) - 0.5f);  // rounded to half here
        ids[i] = 16777216u + 2u * static_cast<std::uint32_t>(i);    // exact in float
    }
    luminance[0] = half(65504.0f);  // largest half
    Imf::FrameBuffer buffer;
    buffer.insert("Y", Imf::Slice::Make(Imf::HALF, luminance.data(), header.dataWindow()));
    buffer.insert("primID", Imf::Slice::Make(Imf::UINT, ids.data(), header.dataWindow()));
    {
        Imf::OutputFile file((dir / "foreign.exr").c_str(), header);
        file.setFrameBuffer(buffer);
        file.writePixels(height);
    }

    Frame frame = readExr(dir / "foreign.exr");
    ASSERT_EQ(frame.width(), width);
    ASSERT_EQ(frame.height(), height);
    ASSERT_EQ(frame.channelNames(), (Names{"Y", "primID"}));
    // Pixel (0, 0) of the frame is the data window's top-left corner.
    for (int y = 0; y < height; ++y) {
        for (int x = 0; x < width; ++x) {
            const int i = y * width + x;
            EXPECT_EQ(frame.at("Y", x, y), static_cast<float>(luminance[i])) << x << "," << y;
            EXPECT_EQ(frame.at("primID", x, y), static_cast<float>(ids[i])) << x << "," << y;
        }
    }
    EXPECT_EQ(frame.at("Y", 0, 0), 65504.0f);
    EXPECT_EQ(frame.at("primID", 3, 2), 16777238.0f);
}

// Foreign files in every layout readExr decodes itself (scanline, lossless, through
// OpenEXRCore) or hands to OpenEXR's InputFile (tiled, lossy): the values must be what
// InputFile itself reads, bit for bit, and must not depend on the thread count.
struct ForeignLayout {
    Imf::Compression compression;
    Imf::LineOrder lineOrder;
    bool tiled;
};

std::ostream& operator<<(std::ostream& out, const ForeignLayout& layout) {
    return out << "compression " << static_cast<int>(layout.compression) << " line order "
               << static_cast<int>(layout.lineOrder) << (layout.tiled ? " tiled" : " scanline");
}

class ExrForeign : public ExrIo, public testing::WithParamInterface<ForeignLayout> {};

// A FLOAT, a HALF and a UINT channel of arbitrary bits (HALF and UINT kept finite and
// below 2^24, which convert exactly), over an offset data window of 37 x 71 pixels:
// more rows than one chunk of any compression (16 for ZIP, 32 for PIZ) and a last
// chunk that is cut short.
void writeForeign(const fs::path& path, const ForeignLayout& layout) {
    const int width = 37, height = 71, x0 = -3, y0 = 5;
    Imf::Header header(64, 128);
    header.dataWindow() = Imath::Box2i({x0, y0}, {x0 + width - 1, y0 + height - 1});
    header.compression() = layout.compression;
    header.lineOrder() = layout.lineOrder;
    header.channels().insert("B", Imf::Channel(Imf::FLOAT));
    header.channels().insert("Y", Imf::Channel(Imf::HALF));
    header.channels().insert("id", Imf::Channel(Imf::UINT));
    std::vector<float> floats(width * height);
    std::vector<half> halves(width * height);
    std::vector<std::uint32_t> ids(width * height);
    std::uint32_t state = 777;
    for (int i = 0; i < width * height; ++i) {
        state = state * 1664525u + 1013904223u;
        floats[i] = i < static_cast<int>(specialValues.size()) ? specialValues[i] : fromBits(state);
        halves[i] = half(static_cast<float>(state >> 20) / 64.0f - 8.0f);
        ids[i] = state >> 8;
    }
    Imf::FrameBuffer buffer;
    buffer.insert("B", Imf::Slice::Make(Imf::FLOAT, floats.data(), header.dataWindow()));
    buffer.insert("Y", Imf::Slice::Make(Imf::HALF, halves.data(), header.dataWindow()));
    buffer.insert("id", Imf::Slice::Make(Imf::UINT, ids.data(), header.dataWindow()));
    if (layout.tiled) {
        header.setTileDescription(Imf::TileDescription(16, 8));
        Imf::TiledOutputFile file(path.c_str(), header);
        file.setFrameBuffer(buffer);
        file.writeTiles(0, file.numXTiles() - 1, 0, file.numYTiles() - 1);
    } else {
        Imf::OutputFile file(path.c_str(), header);
        file.setFrameBuffer(buffer);
        file.writePixels(height);
    }
}

// What OpenEXR's InputFile reads, every channel as float: the reference.
Frame readWithOpenExr(const fs::path& path) {
    Imf::InputFile file(path.c_str());
    const Imath::Box2i& window = file.header().dataWindow();
    Frame frame(window.max.x - window.min.x + 1, window.max.y - window.min.y + 1);
    Imf::FrameBuffer buffer;
    for (auto it = file.header().channels().begin(); it != file.header().channels().end(); ++it) {
        float* pixels = frame.addChannel(it.name()).data();
        buffer.insert(it.name(), Imf::Slice::Make(Imf::FLOAT, pixels, window));
    }
    file.setFrameBuffer(buffer);
    file.readPixels(window.min.y, window.max.y);
    return frame;
}

TEST_P(ExrForeign, ReadsWhatOpenExrReadsOnAnyThreadCount) {
    fs::path path = dir / "foreign.exr";
    writeForeign(path, GetParam());
    Frame expected = readWithOpenExr(path);
    for (unsigned threads : {1u, 2u, 7u}) {
        SCOPED_TRACE("threads " + std::to_string(threads));
        expectBitExact(expected, readExr(path, threads));
    }
    expectBitExact(expected, readExr(path));
}

INSTANTIATE_TEST_SUITE_P(
    Layouts, ExrForeign,
    testing::Values(ForeignLayout{Imf::NO_COMPRESSION, Imf::INCREASING_Y, false},
                    ForeignLayout{Imf::NO_COMPRESSION, Imf::DECREASING_Y, false},
                    ForeignLayout{Imf::RLE_COMPRESSION, Imf::INCREASING_Y, false},
                    ForeignLayout{Imf::ZIPS_COMPRESSION, Imf::INCREASING_Y, false},
                    ForeignLayout{Imf::ZIP_COMPRESSION, Imf::INCREASING_Y, false},
                    ForeignLayout{Imf::ZIP_COMPRESSION, Imf::DECREASING_Y, false},
                    ForeignLayout{Imf::PIZ_COMPRESSION, Imf::INCREASING_Y, false},
                    ForeignLayout{Imf::PXR24_COMPRESSION, Imf::INCREASING_Y, false},
                    ForeignLayout{Imf::B44_COMPRESSION, Imf::INCREASING_Y, false},
                    ForeignLayout{Imf::B44A_COMPRESSION, Imf::INCREASING_Y, false},
                    ForeignLayout{Imf::ZIP_COMPRESSION, Imf::INCREASING_Y, true},
                    ForeignLayout{Imf::NO_COMPRESSION, Imf::INCREASING_Y, true}));

// Every HALF bit pattern (NaN payloads, infinities, denormals) and UINTs beyond 2^24,
// which round to float: converted as OpenEXR's InputFile converts them, bit for bit.
TEST_F(ExrIo, ConvertsEveryHalfAndLargeUintsAsOpenExrDoes) {
    const int width = 256, height = 256;
    Imf::Header header(width, height);
    header.channels().insert("Y", Imf::Channel(Imf::HALF));
    header.channels().insert("id", Imf::Channel(Imf::UINT));
    std::vector<half> halves(width * height);
    std::vector<std::uint32_t> ids(width * height);
    for (int i = 0; i < width * height; ++i) {
        halves[i].setBits(static_cast<unsigned short>(i));
        ids[i] = 0xFFFFFFFFu - static_cast<std::uint32_t>(i) * 65521u;
    }
    Imf::FrameBuffer buffer;
    buffer.insert("Y", Imf::Slice::Make(Imf::HALF, halves.data(), header.dataWindow()));
    buffer.insert("id", Imf::Slice::Make(Imf::UINT, ids.data(), header.dataWindow()));
    for (Imf::Compression compression : {Imf::NO_COMPRESSION, Imf::ZIP_COMPRESSION}) {
        header.compression() = compression;
        fs::path path = dir / "conversions.exr";
        {
            Imf::OutputFile file(path.c_str(), header);
            file.setFrameBuffer(buffer);
            file.writePixels(height);
        }
        expectBitExact(readWithOpenExr(path), readExr(path));
    }
}

// A frame large enough for huge-page planes and a few hundred chunks, decoded on one
// thread and on several: the same bits as written. One channel of arbitrary bits, one
// smooth, so that ZIP chunks are really compressed (OpenEXR stores a chunk as is when
// compressing does not make it smaller) and undone by the predictor.
TEST_F(ExrIo, LargeFrameRoundTripsOnAnyThreadCount) {
    Frame frame(1021, 600);  // 2.3 MiB per plane; rows of an odd byte count
    std::uint32_t state = 99;
    std::span<float> bits = frame.addChannel("R");
    for (float& v : bits) {
        state = state * 1664525u + 1013904223u;
        v = fromBits(state);
    }
    std::span<float> smooth = frame.addChannel("G");
    for (std::size_t i = 0; i < smooth.size(); ++i) {
        smooth[i] = 0.5f + 0.25f * std::sin(0.001f * static_cast<float>(i));
    }
    std::uintmax_t uncompressed = 0;
    for (ExrCompression compression : {ExrCompression::none, ExrCompression::zip}) {
        fs::path path = dir / "large.exr";
        writeExr(frame, path, compression);
        if (compression == ExrCompression::none) uncompressed = fs::file_size(path);
        else EXPECT_LT(fs::file_size(path), uncompressed);  // ZIP chunks were compressed
        for (unsigned threads : {1u, 3u}) {
            SCOPED_TRACE("threads " + std::to_string(threads));
            expectBitExact(frame, readExr(path, threads));
        }
    }
}

TEST_F(ExrIo, MissingFileNamesPath) {
    fs::path path = dir / "nowhere.exr";
    expectNamesPath(imageErrorOf([&] { readExr(path); }), path, "no such file");
}

TEST_F(ExrIo, EmptyFileNamesPath) {
    fs::path path = dir / "empty.exr";
    writeBytes(path, {});
    expectNamesPath(imageErrorOf([&] { readExr(path); }), path, "empty file");
}

TEST_F(ExrIo, DirectoryNamesPath) {
    expectNamesPath(imageErrorOf([&] { readExr(dir); }), dir, "is a directory");
}

TEST_F(ExrIo, GarbageNamesPath) {
    fs::path path = dir / "garbage.exr";
    writeBytes(path, {'h', 'e', 'l', 'l', 'o', ' ', 'w', 'o', 'r', 'l', 'd'});
    expectNamesPath(imageErrorOf([&] { readExr(path); }), path,
                    "not an OpenEXR file (bad magic number)");
}

TEST_F(ExrIo, TruncatedFilesNamePath) {
    fs::path whole = dir / "whole.exr";
    writeExr(patternFrame(), whole, ExrCompression::none);
    std::vector<char> bytes = bytesOf(whole);
    // Cut inside the header, inside the line offset table and inside the pixels.
    for (std::size_t keep : {std::size_t{4}, std::size_t{40}, std::size_t{400},
                             bytes.size() / 2, bytes.size() - 1}) {
        fs::path cut = dir / ("cut" + std::to_string(keep) + ".exr");
        writeBytes(cut, {bytes.begin(), bytes.begin() + static_cast<std::ptrdiff_t>(keep)});
        expectNamesPath(imageErrorOf([&] { readExr(cut); }), cut, "");
    }
}

// The bytes of path with its header's data window made (0,0)-(side-1,side-1): a small
// file whose header claims a huge image.
std::vector<char> withDataWindowSide(const fs::path& path, std::int32_t side) {
    std::vector<char> bytes = bytesOf(path);
    const std::string key("dataWindow\0box2i\0", 17);
    auto at = std::search(bytes.begin(), bytes.end(), key.begin(), key.end());
    EXPECT_NE(at, bytes.end());
    // After the name and type: the attribute's size (4 bytes), then xMin yMin xMax yMax.
    const std::size_t maxAt = static_cast<std::size_t>(at - bytes.begin()) + key.size() + 4 + 8;
    const std::int32_t max = side - 1;  // little-endian, as EXR stores it
    for (std::size_t k = 0; k < 2; ++k) std::memcpy(&bytes[maxAt + 4 * k], &max, 4);
    return bytes;
}

// A fuzzer's find: a small file whose header claimed a frame near the size limit, with
// many channels, made the reader allocate gigabytes before it noticed that the pixel
// data was not there. 5792^2 pixels is just under Frame's limit of 2^25.
TEST_F(ExrIo, AHeaderClaimingMorePixelsThanTheFileHoldsIsRefused) {
    // Ours (read through OpenEXRCore) and a tiled B44 file (through InputFile, whose
    // compressors size their buffers from the header as soon as it opens the file).
    for (int kind = 0; kind < 3; ++kind) {
        fs::path small = dir / "small.exr";
        if (kind < 2) {
            writeExr(patternFrame(), small, kind == 0 ? ExrCompression::none : ExrCompression::zip);
        } else {
            writeForeign(small, ForeignLayout{Imf::B44_COMPRESSION, Imf::INCREASING_Y, true});
        }
        fs::path liar = dir / "liar.exr";
        writeBytes(liar, withDataWindowSide(small, 5792));
        expectNamesPath(imageErrorOf([&] { readExr(liar); }), liar, "the header claims");
        for (unsigned threads : {1u, 2u}) {
            expectNamesPath(imageErrorOf([&] { readExr(liar, threads); }), liar,
                            "the header claims");
        }
    }
}

// Another: OpenEXR 3.1's InputFile allocates an unknown attribute at the size the header
// states before reading it, and reads standard types and channel lists without looking
// at their stated sizes, so a header whose sizes lie is read out of step, and the fuzzer's
// file (channels stated 4 bytes short) then asked for 1.6 GB. Sizes must be true.
TEST_F(ExrIo, AHeaderWhoseAttributeSizesLieIsRefused) {
    fs::path small = dir / "small.exr";
    writeExr(patternFrame(), small, ExrCompression::zip);
    struct Lie {
        std::string attribute;  // name\0type\0, then the size to overwrite
        std::int32_t statedBytes;
        std::string reason;
    };
    const std::vector<Lie> lies = {
        {std::string("dataWindow\0box2i\0", 17), 1634692198,
         "attribute dataWindow (box2i) states 1634692198 bytes, which its value does not have"},
        {std::string("dataWindow\0box2i\0", 17), 12, "attribute dataWindow (box2i) states 12 bytes"},
        {std::string("channels\0chlist\0", 16), 0, "attribute channels (chlist) states 0 bytes"},
        {std::string("compression\0compression\0", 24), -1, "attribute compression (compression) states -1 bytes"},
    };
    for (const Lie& lie : lies) {
        SCOPED_TRACE(lie.reason);
        std::vector<char> bytes = bytesOf(small);
        auto at = std::search(bytes.begin(), bytes.end(), lie.attribute.begin(), lie.attribute.end());
        ASSERT_NE(at, bytes.end());
        std::memcpy(&*(at + static_cast<std::ptrdiff_t>(lie.attribute.size())), &lie.statedBytes, 4);
        fs::path liar = dir / "liar.exr";
        writeBytes(liar, bytes);
        expectNamesPath(imageErrorOf([&] { readExr(liar); }), liar, "corrupt header: " + lie.reason);
    }
}

// Two parts, so that the header walk (checkHeaderFits) crosses a part boundary.
TEST_F(ExrIo, ReadsTheFirstPartOfAMultiPartFile) {
    fs::path path = dir / "parts.exr";
    std::vector<float> first(6 * 4, 0.25f), second(6 * 4, 0.75f);
    std::vector<Imf::Header> headers(2, Imf::Header(6, 4));
    for (int part = 0; part < 2; ++part) {
        headers[part].setName(part == 0 ? "beauty" : "extra");
        headers[part].setType(Imf::SCANLINEIMAGE);
        headers[part].channels().insert("Y", Imf::Channel(Imf::FLOAT));
    }
    {
        Imf::MultiPartOutputFile file(path.c_str(), headers.data(), 2);
        for (int part = 0; part < 2; ++part) {
            Imf::OutputPart out(file, part);
            Imf::FrameBuffer buffer;
            float* values = part == 0 ? first.data() : second.data();
            buffer.insert("Y", Imf::Slice::Make(Imf::FLOAT, values, headers[part].dataWindow()));
            out.setFrameBuffer(buffer);
            out.writePixels(4);
        }
    }
    Frame frame = readExr(path);
    ASSERT_EQ(frame.channelNames(), Names{"Y"});
    EXPECT_EQ(frame.at("Y", 5, 3), 0.25f);
    EXPECT_EQ(frame.metadata().at("name"), "beauty");
}

TEST_F(ExrIo, LossyDwaCompressionIsRefusedWithTheWayOut) {
    for (Imf::Compression compression : {Imf::DWAA_COMPRESSION, Imf::DWAB_COMPRESSION}) {
        fs::path path = dir / "dwa.exr";
        Imf::Header header(8, 8);
        header.compression() = compression;
        header.channels().insert("Y", Imf::Channel(Imf::HALF));
        std::vector<half> luminance(64, half(0.5f));
        Imf::FrameBuffer buffer;
        buffer.insert("Y", Imf::Slice::Make(Imf::HALF, luminance.data(), header.dataWindow()));
        {
            Imf::OutputFile file(path.c_str(), header);
            file.setFrameBuffer(buffer);
            file.writePixels(8);
        }
        const std::string name = compression == Imf::DWAA_COMPRESSION ? "DWAA" : "DWAB";
        expectNamesPath(imageErrorOf([&] { readExr(path); }), path,
                        name + " compression is not supported (lossy): save the file with ZIP");
    }
}

TEST_F(ExrIo, FailedWriteToAMissingDirectoryLeavesNothing) {
    Frame frame(2, 2);
    frame.addChannel("R");
    fs::path path = dir / "missing" / "out.exr";
    expectNamesPath(imageErrorOf([&] { writeExr(frame, path); }), path, "does not exist");
    EXPECT_FALSE(fs::exists(dir / "missing"));
    EXPECT_TRUE(entries().empty());
}

TEST_F(ExrIo, FailedWriteBelowAFileLeavesNothing) {
    Frame frame(2, 2);
    frame.addChannel("R");
    writeExr(frame, dir / "plain.exr");
    fs::path path = dir / "plain.exr" / "out.exr";
    expectNamesPath(imageErrorOf([&] { writeExr(frame, path); }), path, "is not a directory");
    EXPECT_EQ(entries(), Names{"plain.exr"});
}

TEST_F(ExrIo, FailedWriteToAnUnwritableDirectoryLeavesNothing) {
    if (::geteuid() == 0) GTEST_SKIP() << "root may write anywhere";
    Frame frame(2, 2);
    frame.addChannel("R");
    fs::create_directory(dir / "locked");
    fs::permissions(dir / "locked", fs::perms::owner_read | fs::perms::owner_exec);
    fs::path path = dir / "locked" / "out.exr";
    expectNamesPath(imageErrorOf([&] { writeExr(frame, path); }), path,
                    "cannot create temporary file");
    fs::permissions(dir / "locked", fs::perms::owner_all);
    EXPECT_TRUE(fs::is_empty(dir / "locked"));
}

TEST_F(ExrIo, RefusesAFrameWithoutChannels) {
    expectNamesPath(imageErrorOf([&] { writeExr(Frame(2, 2), dir / "none.exr"); }),
                    dir / "none.exr", "no channels");
    EXPECT_TRUE(entries().empty());
}

TEST_F(ExrIo, FailedWriteOntoADirectoryLeavesNoTemporary) {
    Frame frame(2, 2);
    frame.addChannel("R");
    fs::create_directory(dir / "taken.exr");
    // Refused before anything is written (image::checkWritable), not at the rename.
    expectNamesPath(imageErrorOf([&] { writeExr(frame, dir / "taken.exr"); }), dir / "taken.exr",
                    "cannot write: is a directory");
    EXPECT_EQ(entries(), Names{"taken.exr"});
    EXPECT_TRUE(fs::is_directory(dir / "taken.exr"));
}

TEST_F(ExrIo, FailedWriteKeepsThePreviousFileIntact) {
    Frame good(2, 2);
    good.addChannel("R", 1.0f);
    writeExr(good, dir / "out.exr");
    std::vector<char> before = bytesOf(dir / "out.exr");

    // "compression" is a standard attribute of another type; OpenEXR refuses it
    // only once the temporary file exists, so this exercises the cleanup path.
    Frame bad = good;
    bad.metadata()["compression"] = "lots";
    expectNamesPath(imageErrorOf([&] { writeExr(bad, dir / "out.exr"); }), dir / "out.exr",
                    "compression");
    EXPECT_EQ(bytesOf(dir / "out.exr"), before);
    EXPECT_EQ(entries(), Names{"out.exr"});
}

TEST(ExrMagic, RecognizesOnlyTheFourMagicBytes) {
    const unsigned char exr[] = {0x76, 0x2f, 0x31, 0x01, 0x02};
    const unsigned char png[] = {0x89, 'P', 'N', 'G'};
    EXPECT_TRUE(hasExrMagic(exr));
    EXPECT_FALSE(hasExrMagic(png));
    EXPECT_FALSE(hasExrMagic(std::span<const unsigned char>(exr, 3)));
}

}  // namespace
}  // namespace shadecheck::image
