// Tests of writePng and readImage: exact 8-bit levels, orientation, PNG/JPEG/EXR input, errors.
#include "image/png_io.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <string>
#include <vector>

#include <unistd.h>

#include <gtest/gtest.h>

#include "support/image_errors.h"
#include <stb_image.h>
#include <stb_image_write.h>

#include "image/exr_io.h"
#include "image/image_error.h"

namespace shadecheck::image {
namespace {

namespace fs = std::filesystem;
using Bytes = std::vector<unsigned char>;
using Names = std::vector<std::string>;

// A fresh folder per test under the system temp directory, removed afterwards.
class PngIo : public testing::Test {
protected:
    void SetUp() override {
        // Parameterized tests are named like "Case/0": the '/' must not nest folders.
        std::string test = testing::UnitTest::GetInstance()->current_test_info()->name();
        std::replace(test.begin(), test.end(), '/', '_');
        dir = fs::temp_directory_path() /
              ("shadecheck_test_png_io_" + std::to_string(::getpid()) + "_" + test);
        fs::remove_all(dir);
        fs::create_directories(dir);
    }
    void TearDown() override { fs::remove_all(dir); }

    fs::path dir;
};

Bytes bytesOf(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

void writeBytes(const fs::path& path, const Bytes& bytes) {
    std::ofstream out(path, std::ios::binary);
    out.write(reinterpret_cast<const char*>(bytes.data()),
              static_cast<std::streamsize>(bytes.size()));
}

using shadecheck::test_support::expectNamesPath;
using shadecheck::test_support::imageErrorOf;

// Interleaved 8-bit pixels of a deterministic pattern that compresses badly, so that
// encoded files are long enough to cut in the middle of their pixel data.
Bytes noise(int width, int height, int channels) {
    Bytes pixels(static_cast<std::size_t>(width) * height * channels);
    std::uint32_t state = 2024;
    for (unsigned char& value : pixels) {
        state = state * 1664525u + 1013904223u;
        value = static_cast<unsigned char>(state >> 24);
    }
    return pixels;
}

// The reader's promise: a level comes back as exactly level / 255 in float.
float level8(int level) { return static_cast<float>(level) / 255.0f; }

TEST_F(PngIo, WritesRoundedClampedLevels) {
    struct Case {
        float value;
        int level;
    };
    const float nan = std::numeric_limits<float>::quiet_NaN();
    const float inf = std::numeric_limits<float>::infinity();
    const std::vector<Case> cases{
        {-1.0f, 0},
        {0.0f, 0},
        {0.4999f / 255.0f, 0},
        // In float, 0.5f / 255 is a hair above 0.5 / 255, so its exact product is
        // 0.50000003 and it rounds to 1. The exact halves a float can hold are few;
        // 0.5 itself is one (0.5 * 255 = 127.5 -> 128) and the float below it is not.
        {0.5f / 255.0f, 1},
        {1.0f / 255.0f, 1},
        {0.25f, 64},  // 63.75
        {std::nextafter(0.5f, 0.0f), 127},
        {0.5f, 128},
        {0.998f, 254},  // 254.49
        {0.999f, 255},  // 254.745
        {1.0f, 255},
        {7.0f, 255},
        {nan, 0},
        {inf, 255},
        {-inf, 0},
    };
    const int width = static_cast<int>(cases.size());
    Frame frame(width, 1);
    std::span<float> r = frame.addChannel("R");
    std::span<float> g = frame.addChannel("G");
    frame.addChannel("B", 0.75f);  // 191.25 -> 191
    for (int i = 0; i < width; ++i) {
        r[i] = cases[i].value;
        g[i] = cases[width - 1 - i].value;  // reversed, to catch mixed-up channels
    }
    writePng(frame, dir / "levels.png");

    Frame back = readImage(dir / "levels.png");
    ASSERT_EQ(back.channelNames(), (Names{"R", "G", "B"})) << back;  // no alpha
    for (int i = 0; i < width; ++i) {
        EXPECT_EQ(back.at("R", i, 0), level8(cases[i].level)) << "value " << cases[i].value;
        EXPECT_EQ(back.at("G", i, 0), level8(cases[width - 1 - i].level));
        EXPECT_EQ(back.at("B", i, 0), level8(191));
    }
}

TEST_F(PngIo, WritesRowZeroFirst) {
    Frame frame(3, 2);
    frame.addChannel("R");
    frame.addChannel("G");
    frame.addChannel("B");
    for (int x = 0; x < 3; ++x) {
        frame.channel("R")[x] = 1.0f;      // top row red
        frame.channel("B")[3 + x] = 1.0f;  // bottom row blue
    }
    writePng(frame, dir / "rows.png");

    // Decoded by stb directly, whose pixels start with the top row, so this checks the
    // writer on its own; then the round trip through readImage.
    int width = 0, height = 0, channels = 0;
    stbi_uc* pixels = stbi_load((dir / "rows.png").c_str(), &width, &height, &channels, 3);
    ASSERT_NE(pixels, nullptr);
    EXPECT_EQ(Bytes(pixels, pixels + 18),
              (Bytes{255, 0, 0, 255, 0, 0, 255, 0, 0, 0, 0, 255, 0, 0, 255, 0, 0, 255}));
    stbi_image_free(pixels);

    Frame back = readImage(dir / "rows.png");
    EXPECT_EQ(back.at("R", 1, 0), 1.0f);
    EXPECT_EQ(back.at("B", 1, 0), 0.0f);
    EXPECT_EQ(back.at("R", 1, 1), 0.0f);
    EXPECT_EQ(back.at("B", 1, 1), 1.0f);
}

TEST_F(PngIo, ReadsRowZeroFirst) {
    // Written by stb directly, top row red, bottom row blue: checks the reader on its own.
    const Bytes pixels{255, 0, 0, 255, 0, 0, 0, 0, 255, 0, 0, 255};
    ASSERT_TRUE(stbi_write_png((dir / "rows.png").c_str(), 2, 2, 3, pixels.data(), 6));
    Frame frame = readImage(dir / "rows.png");
    EXPECT_EQ(frame.at("R", 0, 0), 1.0f);
    EXPECT_EQ(frame.at("B", 0, 0), 0.0f);
    EXPECT_EQ(frame.at("R", 1, 1), 0.0f);
    EXPECT_EQ(frame.at("B", 1, 1), 1.0f);
}

TEST_F(PngIo, ReadsGreyscaleAsEqualRgb) {
    const Bytes grey{0, 1, 128, 254, 255, 77};
    ASSERT_TRUE(stbi_write_png((dir / "grey.png").c_str(), 3, 2, 1, grey.data(), 3));
    Frame frame = readImage(dir / "grey.png");
    ASSERT_EQ(frame.channelNames(), (Names{"R", "G", "B"}));
    for (std::size_t i = 0; i < grey.size(); ++i) {
        for (const char* name : {"R", "G", "B"}) {
            EXPECT_EQ(frame.channel(name)[i], level8(grey[i])) << name << " " << i;
        }
    }
}

TEST_F(PngIo, ReadsAlphaWhenTheFileHasIt) {
    const Bytes rgba{10, 20, 30, 40, 250, 251, 252, 0};
    ASSERT_TRUE(stbi_write_png((dir / "rgba.png").c_str(), 2, 1, 4, rgba.data(), 8));
    Frame frame = readImage(dir / "rgba.png");
    ASSERT_EQ(frame.channelNames(), (Names{"R", "G", "B", "A"}));
    EXPECT_EQ(frame.at("R", 0, 0), level8(10));
    EXPECT_EQ(frame.at("G", 0, 0), level8(20));
    EXPECT_EQ(frame.at("B", 0, 0), level8(30));
    EXPECT_EQ(frame.at("A", 0, 0), level8(40));
    EXPECT_EQ(frame.at("B", 1, 0), level8(252));
    EXPECT_EQ(frame.at("A", 1, 0), 0.0f);

    const Bytes greyAlpha{90, 200};
    ASSERT_TRUE(stbi_write_png((dir / "ga.png").c_str(), 1, 1, 2, greyAlpha.data(), 2));
    Frame grey = readImage(dir / "ga.png");
    ASSERT_EQ(grey.channelNames(), (Names{"R", "G", "B", "A"}));
    EXPECT_EQ(grey.at("G", 0, 0), level8(90));
    EXPECT_EQ(grey.at("A", 0, 0), level8(200));
}

// CRC-32 as PNG chunks use it (bitwise; a table is not worth it for a few bytes).
std::uint32_t crc32(const Bytes& bytes) {
    std::uint32_t crc = 0xffffffffu;
    for (unsigned char byte : bytes) {
        crc ^= byte;
        for (int bit = 0; bit < 8; ++bit) crc = (crc >> 1) ^ (0xedb88320u & (0u - (crc & 1u)));
    }
    return ~crc;
}

void appendBigEndian(Bytes& out, std::uint32_t value) {
    for (int shift = 24; shift >= 0; shift -= 8) {
        out.push_back(static_cast<unsigned char>(value >> shift));
    }
}

void appendChunk(Bytes& png, const char* type, const Bytes& data) {
    appendBigEndian(png, static_cast<std::uint32_t>(data.size()));
    Bytes typed(type, type + 4);
    typed.insert(typed.end(), data.begin(), data.end());
    png.insert(png.end(), typed.begin(), typed.end());
    appendBigEndian(png, crc32(typed));
}

// A one-row 16-bit greyscale PNG, built by hand because stb cannot write 16 bits:
// the pixel data is one zlib "stored" (uncompressed) block.
Bytes greyPng16(const std::vector<std::uint16_t>& levels) {
    Bytes png{0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
    Bytes header;
    appendBigEndian(header, static_cast<std::uint32_t>(levels.size()));  // width
    appendBigEndian(header, 1);                                          // height
    header.insert(header.end(), {16, 0, 0, 0, 0});  // depth 16, grey, deflate, filter, no interlace
    appendChunk(png, "IHDR", header);

    Bytes row{0};  // filter type "none"
    for (std::uint16_t level : levels) {
        row.push_back(static_cast<unsigned char>(level >> 8));
        row.push_back(static_cast<unsigned char>(level & 0xff));
    }
    const auto length = static_cast<std::uint16_t>(row.size());
    const auto inverted = static_cast<std::uint16_t>(~length);
    Bytes zlib{0x78, 0x01, 0x01};  // zlib header; final block, stored
    for (std::uint16_t field : {length, inverted}) {  // LEN and NLEN, little-endian
        zlib.push_back(static_cast<unsigned char>(field & 0xff));
        zlib.push_back(static_cast<unsigned char>(field >> 8));
    }
    zlib.insert(zlib.end(), row.begin(), row.end());
    std::uint32_t a = 1, b = 0;  // Adler-32 of the uncompressed bytes
    for (unsigned char byte : row) {
        a = (a + byte) % 65521;
        b = (b + a) % 65521;
    }
    appendBigEndian(zlib, (b << 16) | a);
    appendChunk(png, "IDAT", zlib);
    appendChunk(png, "IEND", {});
    return png;
}

TEST_F(PngIo, Reads16BitPngsAsLevelOver65535) {
    const std::vector<std::uint16_t> levels{0, 1, 0x1234, 0x8000, 0xffff};
    writeBytes(dir / "deep.png", greyPng16(levels));
    Frame frame = readImage(dir / "deep.png");
    ASSERT_EQ(frame.width(), 5);
    for (int x = 0; x < 5; ++x) {
        const float expected = static_cast<float>(levels[x]) / 65535.0f;
        EXPECT_EQ(frame.at("R", x, 0), expected) << x;
        EXPECT_EQ(frame.at("B", x, 0), expected) << x;
    }
    EXPECT_NE(frame.at("R", 1, 0), 0.0f);  // an 8-bit read would have lost level 1
}

// Our encoder (per-row filters, zlib) against stb's decoder: the levels come back exactly,
// for noise (no filter helps), gradients (Sub, Up, Average, Paeth help) and flat rows,
// and odd sizes; a smooth picture is far smaller than its raw levels.
TEST_F(PngIo, EncodedPngsDecodeToTheirLevels) {
    for (const auto& [width, height] : {std::pair{1, 1}, std::pair{7, 3}, std::pair{64, 48}, std::pair{257, 5}}) {
        SCOPED_TRACE(std::to_string(width) + "x" + std::to_string(height));
        Bytes pixels = noise(width, height, 3);
        for (int y = 0; y < height; ++y) {
            for (int x = 0; x < width; ++x) {
                unsigned char* p = &pixels[(static_cast<std::size_t>(y) * width + x) * 3];
                if (y % 4 == 1) p[0] = p[1] = p[2] = static_cast<unsigned char>(x * 3);      // a ramp along the row
                if (y % 4 == 2) p[0] = p[1] = p[2] = static_cast<unsigned char>(y * 5);      // flat
                if (y % 4 == 3) p[0] = static_cast<unsigned char>(x + y), p[1] = 40, p[2] = static_cast<unsigned char>(x * y);
            }
        }
        const std::vector<std::uint8_t> png = encodePngRgb8(width, height, pixels);
        int w = 0, h = 0, channels = 0;
        unsigned char* decoded = stbi_load_from_memory(png.data(), static_cast<int>(png.size()), &w, &h, &channels, 3);
        ASSERT_NE(nullptr, decoded) << stbi_failure_reason();
        EXPECT_EQ(width, w);
        EXPECT_EQ(height, h);
        EXPECT_TRUE(std::equal(pixels.begin(), pixels.end(), decoded));
        stbi_image_free(decoded);
    }
    Bytes smooth;
    for (int i = 0; i < 256 * 256; ++i) smooth.insert(smooth.end(), {static_cast<unsigned char>(i % 256), static_cast<unsigned char>(i / 256), 90});
    EXPECT_LT(encodePngRgb8(256, 256, smooth).size(), smooth.size() / 50);
}

TEST_F(PngIo, ReadsJpeg) {
    const int width = 16, height = 16;
    Bytes pixels;
    for (int i = 0; i < width * height; ++i) pixels.insert(pixels.end(), {200, 100, 50});
    ASSERT_TRUE(stbi_write_jpg((dir / "flat.jpg").c_str(), width, height, 3, pixels.data(), 100));
    Frame frame = readImage(dir / "flat.jpg");
    ASSERT_EQ(frame.width(), width);
    ASSERT_EQ(frame.channelNames(), (Names{"R", "G", "B"}));
    // JPEG is lossy even at quality 100 (color conversion and DCT rounding); a flat
    // color survives within a couple of levels.
    const float tolerance = 2.0f / 255.0f;
    for (int y = 0; y < height; y += 5) {
        for (int x = 0; x < width; x += 5) {
            EXPECT_NEAR(frame.at("R", x, y), 200.0f / 255.0f, tolerance);
            EXPECT_NEAR(frame.at("G", x, y), 100.0f / 255.0f, tolerance);
            EXPECT_NEAR(frame.at("B", x, y), 50.0f / 255.0f, tolerance);
        }
    }
}

TEST_F(PngIo, TellsFormatsApartByContentNotExtension) {
    Frame frame(2, 1);
    frame.addChannel("R", 0.123f);  // not a multiple of 1/255: survives only in EXR
    frame.addChannel("G");
    frame.addChannel("B");
    writeExr(frame, dir / "really_exr.png");
    EXPECT_EQ(readImage(dir / "really_exr.png").at("R", 1, 0), 0.123f);

    writePng(frame, dir / "really_png.exr");
    EXPECT_EQ(readImage(dir / "really_png.exr").at("R", 1, 0), level8(31));  // 31.365
}

TEST_F(PngIo, RejectsOtherFormats) {
    const Bytes pixels(12, 128);
    ASSERT_TRUE(stbi_write_bmp((dir / "image.bmp").c_str(), 2, 2, 3, pixels.data()));
    expectNamesPath(imageErrorOf([&] { readImage(dir / "image.bmp"); }), dir / "image.bmp",
                    "unrecognized image format (expected OpenEXR, PNG or JPEG)");
}

TEST_F(PngIo, MissingEmptyGarbageAndDirectoryNamePath) {
    expectNamesPath(imageErrorOf([&] { readImage(dir / "none.png"); }), dir / "none.png",
                    "no such file");
    writeBytes(dir / "empty.png", {});
    expectNamesPath(imageErrorOf([&] { readImage(dir / "empty.png"); }), dir / "empty.png",
                    "empty file");
    writeBytes(dir / "garbage.png", Bytes(100, 0x5a));
    expectNamesPath(imageErrorOf([&] { readImage(dir / "garbage.png"); }), dir / "garbage.png",
                    "unrecognized image format");
    expectNamesPath(imageErrorOf([&] { readImage(dir); }), dir, "is a directory");
}

TEST_F(PngIo, TruncatedPngNamesPath) {
    const Bytes pixels = noise(32, 32, 3);
    ASSERT_TRUE(stbi_write_png((dir / "whole.png").c_str(), 32, 32, 3, pixels.data(), 96));
    const Bytes whole = bytesOf(dir / "whole.png");
    // Inside the signature, inside IHDR, inside the pixel data, and inside IEND (stb
    // alone would decode the last two without complaint).
    for (std::size_t keep : {std::size_t{8}, std::size_t{20}, whole.size() / 2, whole.size() - 12,
                             whole.size() - 1}) {
        fs::path cut = dir / ("cut" + std::to_string(keep) + ".png");
        writeBytes(cut, Bytes(whole.begin(), whole.begin() + static_cast<std::ptrdiff_t>(keep)));
        expectNamesPath(imageErrorOf([&] { readImage(cut); }), cut, "cannot read PNG file");
    }
}

TEST_F(PngIo, CorruptPngNamesPath) {
    const Bytes pixels = noise(32, 32, 3);
    ASSERT_TRUE(stbi_write_png((dir / "whole.png").c_str(), 32, 32, 3, pixels.data(), 96));
    Bytes bytes = bytesOf(dir / "whole.png");
    // Overwrite the middle of the compressed data, keeping the file's ends intact.
    std::fill(bytes.begin() + 60, bytes.end() - 40, 0xff);
    writeBytes(dir / "corrupt.png", bytes);
    expectNamesPath(imageErrorOf([&] { readImage(dir / "corrupt.png"); }), dir / "corrupt.png",
                    "corrupt or truncated (stb_image: ");
}

// A fuzzer's find: stb sizes its inflate buffer from the header, so a small PNG whose
// IHDR claims a large image made it allocate 1.5 GB before decoding anything.
TEST_F(PngIo, APngClaimingMorePixelsThanItCanHoldIsRefused) {
    const Bytes pixels = noise(4, 4, 3);
    ASSERT_TRUE(stbi_write_png((dir / "small.png").c_str(), 4, 4, 3, pixels.data(), 12));
    Bytes bytes = bytesOf(dir / "small.png");
    // IHDR's width and height, big-endian, at bytes 16 and 20: 5000 x 5000 is within
    // Frame's size limit, and its 75 MB of pixel data cannot come out of 100 bytes.
    for (std::size_t at : {std::size_t{16}, std::size_t{20}}) {
        bytes[at] = 0;
        bytes[at + 1] = 0;
        bytes[at + 2] = 5000 >> 8;
        bytes[at + 3] = 5000 & 0xff;
    }
    writeBytes(dir / "liar.png", bytes);
    expectNamesPath(imageErrorOf([&] { readImage(dir / "liar.png"); }), dir / "liar.png",
                    "cannot read PNG file: the header claims 5000x5000 pixels, more than a file of");
}

// Another: a chunk whose stated length is far beyond the file's end (stb allocates it).
TEST_F(PngIo, APngChunkLongerThanTheFileIsRefused) {
    const Bytes pixels = noise(4, 4, 3);
    ASSERT_TRUE(stbi_write_png((dir / "small.png").c_str(), 4, 4, 3, pixels.data(), 12));
    Bytes bytes = bytesOf(dir / "small.png");
    // The first chunk after IHDR (8 + 25 bytes in) is IDAT: state 654 MB for it.
    ASSERT_EQ(std::string(bytes.begin() + 37, bytes.begin() + 41), "IDAT");
    const Bytes length{0x27, 0x00, 0x00, 0x18};
    std::copy(length.begin(), length.end(), bytes.begin() + 33);
    writeBytes(dir / "liar.png", bytes);
    expectNamesPath(imageErrorOf([&] { readImage(dir / "liar.png"); }), dir / "liar.png",
                    "cannot read PNG file: chunk IDAT claims 654311448 bytes, more than the file holds");
}

TEST_F(PngIo, TruncatedJpegNamesPath) {
    const Bytes pixels = noise(32, 32, 3);
    ASSERT_TRUE(stbi_write_jpg((dir / "whole.jpg").c_str(), 32, 32, 3, pixels.data(), 90));
    const Bytes whole = bytesOf(dir / "whole.jpg");
    for (std::size_t keep : {std::size_t{3}, std::size_t{20}, std::size_t{200}, whole.size() / 2,
                             whole.size() - 2}) {
        fs::path cut = dir / ("cut" + std::to_string(keep) + ".jpg");
        writeBytes(cut, Bytes(whole.begin(), whole.begin() + static_cast<std::ptrdiff_t>(keep)));
        expectNamesPath(imageErrorOf([&] { readImage(cut); }), cut, "cannot read JPEG file");
    }
}

TEST_F(PngIo, WriteNeedsRgbAndLeavesNoFileOnFailure) {
    Frame frame(2, 2);
    frame.addChannel("R");
    frame.addChannel("G");
    expectNamesPath(imageErrorOf([&] { writePng(frame, dir / "out.png"); }), dir / "out.png",
                    "no channel B in Frame 2x2 [R G]");
    frame.addChannel("B");
    fs::path nowhere = dir / "missing" / "out.png";
    expectNamesPath(imageErrorOf([&] { writePng(frame, nowhere); }), nowhere, "does not exist");
    EXPECT_TRUE(fs::is_empty(dir));

    writePng(frame, dir / "out.png");
    EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator()), 1);
}

}  // namespace
}  // namespace shadecheck::image
