// SHA-256 (FIPS 180-4), for the provenance record's file and source hashes.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <span>
#include <string>
#include <string_view>

namespace shadecheck::image {

// Incremental: update() with the bytes in any pieces, then digest() once. SHA-256
// rather than a shorter hash so that a record can be checked with `sha256sum FILE`.
class Sha256 {
public:
    Sha256();
    void update(std::span<const unsigned char> bytes);
    void update(std::string_view text);
    // The 32-byte digest; the object is spent afterwards (call no more update()).
    std::array<std::uint8_t, 32> digest();

private:
    std::array<std::uint32_t, 8> state;
    std::array<unsigned char, 64> buffer{};
    std::size_t buffered = 0;
    std::uint64_t totalBytes = 0;
};

// The digest as 64 lowercase hex digits, as sha256sum prints it.
std::string toHex(std::span<const std::uint8_t> digest);
std::string sha256Hex(std::string_view text);

// The SHA-256 of a file's bytes, read in pieces. Throws FileError naming the path when
// it cannot be opened or read.
std::string fileSha256(const std::filesystem::path& path);

// The compression function (FIPS 180-4, 6.2.2) two ways, exposed so that tests hold
// one to the other: in portable C++, and with the x86 SHA extensions (SHA-NI), about 5x
// faster, which Sha256 uses where the CPU has them (hashing compare's inputs, 2 x 92
// MB, took 1.1 s portable). compressWithShaExtensions requires shaExtensionsAvailable().
namespace sha256_detail {
using State = std::array<std::uint32_t, 8>;
void compressPortable(State& state, const unsigned char* block);
bool shaExtensionsAvailable();
void compressWithShaExtensions(State& state, const unsigned char* block);
}  // namespace sha256_detail

}  // namespace shadecheck::image
