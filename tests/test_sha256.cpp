// image/sha256.h against the published test vectors of FIPS 180-4 (NIST's examples
// and the one-million-'a' message) and sha256sum's view of a file.
#include <string>

#include <gtest/gtest.h>

#include "image/image_error.h"
#include "image/sha256.h"
#include "support/run_command.h"
#include "support/temp_dir.h"

namespace {

using shadecheck::image::fileSha256;
using shadecheck::image::Sha256;
using shadecheck::image::sha256Hex;
using shadecheck::image::toHex;

TEST(Sha256, MatchesThePublishedVectors) {
    EXPECT_EQ(sha256Hex(""), "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
    EXPECT_EQ(sha256Hex("abc"), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
    // 448 bits: the padding needs a block of its own.
    EXPECT_EQ(sha256Hex("abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq"),
              "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1");
    EXPECT_EQ(sha256Hex("abcdefghbcdefghicdefghijdefghijkefghijklfghijklmghijklmnhijklmnoijklmnopjklmnopqklmnopqrlmnopqrsmnopqrstnopqrstu"),
              "cf5b16a778af8380036ce59e7b0492370b249b11e8f07a51afac45037afee9d1");
    EXPECT_EQ(sha256Hex(std::string(1000000, 'a')), "cdc76e5c9914fb9281a1c7e284d73e67f1809a48a497200e046d39ccc7112cd0");
}

// Every split of a message across update() calls gives its one-call digest, block
// boundaries and the 55/56/64-byte padding edges included.
TEST(Sha256, PiecesGiveTheWholeMessagesDigest) {
    for (std::size_t size : {0u, 1u, 55u, 56u, 63u, 64u, 65u, 119u, 120u, 128u, 200u}) {
        std::string message;
        for (std::size_t i = 0; i < size; ++i) message += static_cast<char>('a' + i * 7 % 26);
        const std::string whole = sha256Hex(message);
        for (std::size_t cut = 0; cut <= size; cut += 13) {
            Sha256 hash;
            hash.update(std::string_view(message).substr(0, cut));
            hash.update(std::string_view(message).substr(cut));
            EXPECT_EQ(toHex(hash.digest()), whole) << size << " bytes cut at " << cut;
        }
    }
}

// The SHA-NI path is what the vectors above ran through where the CPU has it; the
// portable one must give the same state for any block and any state.
TEST(Sha256, BothCompressionFunctionsAgree) {
    namespace detail = shadecheck::image::sha256_detail;
    if (!detail::shaExtensionsAvailable()) GTEST_SKIP() << "no SHA extensions: the vectors tested the portable path";
    std::uint32_t seed = 12345;
    const auto next = [&seed] { return seed = seed * 1664525u + 1013904223u; };  // any sequence will do
    for (int n = 0; n < 2000; ++n) {
        unsigned char block[64];
        for (unsigned char& byte : block) byte = static_cast<unsigned char>(next() >> 24);
        detail::State portable;
        for (std::uint32_t& word : portable) word = next();
        detail::State fast = portable;
        detail::compressPortable(portable, block);
        detail::compressWithShaExtensions(fast, block);
        ASSERT_EQ(portable, fast) << "block " << n;
    }
}

TEST(Sha256, AFilesHashIsSha256sums) {
    shadecheck::test_support::TempDir dir("sha256");
    std::string bytes;
    for (int i = 0; i < 200000; ++i) bytes += static_cast<char>(i * 31 % 256);  // several read pieces, every byte value
    const std::string path = dir.write("bytes.bin", bytes);
    const auto sum = shadecheck::test_support::runCommand("sha256sum '" + path + "'");
    ASSERT_EQ(sum.exitCode, 0) << sum.err;
    EXPECT_EQ(fileSha256(path), sum.out.substr(0, 64));
    EXPECT_EQ(fileSha256(path), sha256Hex(bytes));
    EXPECT_THROW(fileSha256(dir.file("missing.bin")), shadecheck::image::FileError);
}

}  // namespace
