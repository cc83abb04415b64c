// Tests of Frame: sizes, channel bookkeeping, layers and pixel addressing.
#include "image/frame.h"

#include <algorithm>
#include <cstdint>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>

namespace shadecheck::image {
namespace {

using Names = std::vector<std::string>;

// The message of the exception fn throws, or "" if it throws nothing or another type.
template <typename Exception, typename Fn>
std::string messageOf(Fn fn) {
    try {
        fn();
    } catch (const Exception& error) {
        return error.what();
    }
    return "";
}

TEST(Frame, StartsWithSizeAndNoChannels) {
    Frame frame(640, 480);
    EXPECT_EQ(frame.width(), 640);
    EXPECT_EQ(frame.height(), 480);
    EXPECT_EQ(frame.pixelCount(), 640u * 480u);
    EXPECT_TRUE(frame.channelNames().empty());
    EXPECT_TRUE(frame.layers().empty());
    EXPECT_TRUE(frame.metadata().empty());
}

TEST(Frame, RejectsNonPositiveAndAbsurdSizes) {
    EXPECT_THROW(Frame(0, 10), std::invalid_argument);
    EXPECT_THROW(Frame(10, 0), std::invalid_argument);
    EXPECT_THROW(Frame(-1, 10), std::invalid_argument);
    EXPECT_THROW(Frame(10, -5), std::invalid_argument);
    EXPECT_THROW(Frame(16385, 1), std::invalid_argument);
    EXPECT_THROW(Frame(1, 16385), std::invalid_argument);
    EXPECT_THROW(Frame(16384, 16384), std::invalid_argument);  // 2^28 pixels > 2^25
    EXPECT_THROW(Frame(8193, 4096), std::invalid_argument);    // one column over 2^25
    EXPECT_THROW(Frame(-65536, -65536), std::invalid_argument);  // product would be positive

    // The largest allowed sizes are fine (no channels, so nothing is allocated).
    EXPECT_EQ(Frame(16384, 2048).pixelCount(), std::size_t{1} << 25);
    EXPECT_EQ(Frame(2048, 16384).pixelCount(), std::size_t{1} << 25);
    EXPECT_EQ(Frame(1, 1).pixelCount(), 1u);

    std::string message = messageOf<std::invalid_argument>([] { Frame(0, 7); });
    EXPECT_NE(message.find("0x7"), std::string::npos) << message;
}

TEST(Frame, AddChannelFillsAndReturnsItsPixels) {
    Frame frame(3, 2);
    std::span<float> red = frame.addChannel("R", 0.25f);
    ASSERT_EQ(red.size(), 6u);
    for (float value : red) EXPECT_EQ(value, 0.25f);
    for (float value : frame.addChannel("G")) EXPECT_EQ(value, 0.0f);

    red[4] = 9.0f;
    EXPECT_EQ(frame.channel("R")[4], 9.0f);
    EXPECT_TRUE(frame.hasChannel("R"));
    EXPECT_TRUE(frame.hasChannel("G"));
    EXPECT_FALSE(frame.hasChannel("B"));
    EXPECT_FALSE(frame.hasChannel("r"));  // names are case sensitive, as in OpenEXR
}

// Planes of 2 MiB and more get their own huge-page mapping (plane_allocator.h): they
// must behave like any other, filled, aligned for floats, copied deeply.
TEST(Frame, LargePlanesAreFilledAndCopiedLikeSmallOnes) {
    Frame frame(1024, 1024);  // 4 MiB per plane
    std::span<float> large = frame.addChannel("R", 0.5f);
    EXPECT_EQ(reinterpret_cast<std::uintptr_t>(large.data()) % alignof(float), 0u);
    EXPECT_TRUE(std::all_of(large.begin(), large.end(), [](float v) { return v == 0.5f; }));
    for (float value : frame.addChannel("G")) ASSERT_EQ(value, 0.0f);
    large.back() = 7.0f;

    Frame copy = frame;
    EXPECT_EQ(copy.at("R", 1023, 1023), 7.0f);
    EXPECT_EQ(copy.at("R", 0, 0), 0.5f);
    copy.channel("R")[0] = 1.0f;
    EXPECT_EQ(frame.at("R", 0, 0), 0.5f);  // a copy owns its own planes

    Frame moved = std::move(copy);
    EXPECT_EQ(moved.at("R", 0, 0), 1.0f);
    EXPECT_EQ(moved.at("G", 512, 512), 0.0f);
}

// A freed plane's memory serves the next plane of its size (plane_allocator.cpp,
// PlaneCache: no page faults for a run's second frame), and what its last owner wrote
// never shows through a filled channel.
TEST(Frame, AFreedPlaneIsReusedAndRefilled) {
#if defined(__SANITIZE_ADDRESS__)
    GTEST_SKIP() << "the cache is off under AddressSanitizer";
#endif
    const float* first = nullptr;
    {
        Frame frame(640, 480);
        std::span<float> plane = frame.addChannel("R");
        std::fill(plane.begin(), plane.end(), 7.0f);
        first = plane.data();
    }
    Frame next(640, 480);
    std::span<float> plane = next.addChannel("G", 0.5f);
    EXPECT_EQ(plane.data(), first);
    EXPECT_TRUE(std::all_of(plane.begin(), plane.end(), [](float v) { return v == 0.5f; }));
    Frame other(320, 240);  // another size: fresh memory, not the block in use
    EXPECT_NE(other.addChannel("B").data(), first);
}

// Blocks from 64 KiB up to 2 MiB are cut from 32 MiB huge-page slabs, one size per slab
// (plane_allocator.cpp, SlabPool): more blocks than one slab holds, of two sizes, must
// be distinct, aligned, never overlapping and each keep what was written to it; a freed
// block serves the next block of its size only.
TEST(Frame, MediumBlocksFromSlabsNeverOverlap) {
#if defined(__SANITIZE_ADDRESS__)
    GTEST_SKIP() << "the pools are off under AddressSanitizer";
#endif
    const std::size_t sizes[] = {std::size_t{640} * 480 * sizeof(float), (std::size_t{64} << 10) + 4};
    std::vector<std::pair<std::uintptr_t, std::size_t>> blocks;
    for (int i = 0; i < 60; ++i) {  // 60 x 1.2 MB: more than two slabs
        for (const std::size_t bytes : sizes) {
            auto* block = static_cast<unsigned char*>(detail::allocatePlane(bytes));
            EXPECT_EQ(reinterpret_cast<std::uintptr_t>(block) % 64, 0u);
            std::fill(block, block + bytes, static_cast<unsigned char>(blocks.size()));
            blocks.emplace_back(reinterpret_cast<std::uintptr_t>(block), bytes);
        }
    }
    std::vector<std::pair<std::uintptr_t, std::size_t>> sorted = blocks;
    std::sort(sorted.begin(), sorted.end());
    for (std::size_t i = 1; i < sorted.size(); ++i) {
        EXPECT_GE(sorted[i].first, sorted[i - 1].first + sorted[i - 1].second) << "blocks " << i - 1 << " and " << i;
    }
    for (std::size_t i = 0; i < blocks.size(); ++i) {
        const auto* block = reinterpret_cast<const unsigned char*>(blocks[i].first);
        const auto mark = static_cast<unsigned char>(i);
        ASSERT_TRUE(std::all_of(block, block + blocks[i].second, [mark](unsigned char b) { return b == mark; }))
            << "block " << i << " was overwritten";
    }
    const auto [freedAt, freedBytes] = blocks[10];
    detail::deallocatePlane(reinterpret_cast<void*>(freedAt), freedBytes);
    void* otherSize = detail::allocatePlane(sizes[1]);
    EXPECT_NE(reinterpret_cast<std::uintptr_t>(otherSize), freedAt);
    void* sameSize = detail::allocatePlane(freedBytes);
    EXPECT_EQ(reinterpret_cast<std::uintptr_t>(sameSize), freedAt);
    blocks[10].first = reinterpret_cast<std::uintptr_t>(sameSize);
    detail::deallocatePlane(otherSize, sizes[1]);
    for (const auto& [at, bytes] : blocks) detail::deallocatePlane(reinterpret_cast<void*>(at), bytes);
    // Everything went back: the slabs serve again.
    void* again = detail::allocatePlane(sizes[0]);
    EXPECT_NE(again, nullptr);
    detail::deallocatePlane(again, sizes[0]);
}

TEST(Frame, AddChannelForOverwriteChecksNamesAndKeepsWhatIsWritten) {
    Frame frame(1024, 1024);
    frame.addChannel("R");
    EXPECT_THROW(frame.addChannelForOverwrite("R"), std::invalid_argument);
    EXPECT_THROW(frame.addChannelForOverwrite(""), std::invalid_argument);
    EXPECT_EQ(frame.channelNames(), (Names{"R"}));  // a refused name leaves no trace

    Frame tiny(3, 2);
    EXPECT_EQ(tiny.addChannelForOverwrite("G").size(), 6u);
    std::span<float> large = frame.addChannelForOverwrite("G");
    ASSERT_EQ(large.size(), frame.pixelCount());
    for (std::size_t i = 0; i < large.size(); ++i) large[i] = static_cast<float>(i % 977);
    EXPECT_EQ(frame.at("G", 1023, 1023), static_cast<float>((1024u * 1024u - 1) % 977));
    EXPECT_EQ(Frame(frame).at("G", 5, 0), 5.0f);
    EXPECT_EQ(frame.channelNames(), (Names{"R", "G"}));
}

TEST(Frame, SpansStayValidWhenMoreChannelsAreAdded) {
    Frame frame(4, 4);
    std::span<float> first = frame.addChannel("R");
    const float* before = first.data();
    for (int i = 0; i < 40; ++i) frame.addChannel("extra" + std::to_string(i));
    EXPECT_EQ(frame.channel("R").data(), before);
    first[0] = 3.0f;
    EXPECT_EQ(frame.at("R", 0, 0), 3.0f);
}

TEST(Frame, RejectsDuplicateAndEmptyChannelNames) {
    Frame frame(2, 2);
    frame.addChannel("N.X", 1.0f);
    EXPECT_THROW(frame.addChannel("N.X"), std::invalid_argument);
    EXPECT_THROW(frame.addChannel(""), std::invalid_argument);
    EXPECT_EQ(frame.channelNames(), Names{"N.X"});
    EXPECT_EQ(frame.channel("N.X")[0], 1.0f);  // the failed add did not reset it
}

TEST(Frame, MissingChannelErrorNamesItAndListsThePresentOnes) {
    Frame frame(2, 2);
    frame.addChannel("R");
    frame.addChannel("specular.R");
    std::string message = messageOf<std::out_of_range>([&] { frame.channel("N.Z"); });
    EXPECT_NE(message.find("'N.Z'"), std::string::npos) << message;
    EXPECT_NE(message.find("R specular.R"), std::string::npos) << message;

    const Frame& constFrame = frame;
    EXPECT_THROW(constFrame.channel("G"), std::out_of_range);
    EXPECT_THROW(constFrame.at("G", 0, 0), std::out_of_range);

    std::string none = messageOf<std::out_of_range>([] { Frame(1, 1).channel("R"); });
    EXPECT_NE(none.find("none"), std::string::npos) << none;
}

TEST(Frame, ChannelNamesKeepInsertionOrder) {
    Frame frame(1, 1);
    Names order{"R", "G", "B", "A", "N.X", "N.Y", "N.Z", "specular.R", "primID", "P.Z"};
    for (const std::string& name : order) frame.addChannel(name);
    EXPECT_EQ(frame.channelNames(), order);
}

TEST(Frame, AtCountsRowsFromTheTop) {
    Frame frame(3, 2);
    std::span<float> values = frame.addChannel("Y");
    // Storage is row-major from the top: index y * width + x.
    for (std::size_t i = 0; i < values.size(); ++i) values[i] = static_cast<float>(i);
    EXPECT_EQ(frame.at("Y", 0, 0), 0.0f);  // top left
    EXPECT_EQ(frame.at("Y", 2, 0), 2.0f);  // top right
    EXPECT_EQ(frame.at("Y", 0, 1), 3.0f);  // bottom left
    EXPECT_EQ(frame.at("Y", 2, 1), 5.0f);  // bottom right

    EXPECT_THROW(frame.at("Y", 3, 0), std::out_of_range);
    EXPECT_THROW(frame.at("Y", 0, 2), std::out_of_range);
    EXPECT_THROW(frame.at("Y", -1, 0), std::out_of_range);
    EXPECT_THROW(frame.at("Y", 0, -1), std::out_of_range);
}

TEST(Frame, LayersAreTheDistinctPrefixesBeforeTheLastDot) {
    Frame frame(1, 1);
    for (const char* name : {"R", "G", "B", "A", "specular.R", "N.X", "N.Y", "N.Z", "primID",
                             "diffuse.indirect.R", "diffuse.indirect.G", "diffuse.R"}) {
        frame.addChannel(name);
    }
    EXPECT_EQ(frame.layers(), (Names{"N", "diffuse", "diffuse.indirect", "specular"}));
    EXPECT_EQ(frame.layerChannels("N"), (Names{"N.X", "N.Y", "N.Z"}));
    EXPECT_EQ(frame.layerChannels("diffuse"), Names{"diffuse.R"});
    EXPECT_EQ(frame.layerChannels("diffuse.indirect"),
              (Names{"diffuse.indirect.R", "diffuse.indirect.G"}));
    EXPECT_EQ(frame.layerChannels(""), (Names{"R", "G", "B", "A", "primID"}));
    EXPECT_TRUE(frame.layerChannels("P").empty());
}

TEST(Frame, LayerOfSplitsAtTheLastDot) {
    EXPECT_EQ(layerOf("specular.R"), "specular");
    EXPECT_EQ(layerOf("diffuse.indirect.R"), "diffuse.indirect");
    EXPECT_EQ(layerOf("objectID"), "");
}

TEST(Frame, MetadataIsKeptWithTheFrame) {
    Frame frame(1, 1);
    frame.metadata()["effects"] = "shadows attenuation";
    const Frame copy = frame;
    EXPECT_EQ(copy.metadata().at("effects"), "shadows attenuation");
}

TEST(Frame, PrintsSizeAndChannels) {
    Frame frame(3, 2);
    frame.addChannel("R");
    frame.addChannel("N.X");
    std::ostringstream out;
    out << frame;
    EXPECT_EQ(out.str(), "Frame 3x2 [R N.X]");
}

}  // namespace
}  // namespace shadecheck::image
