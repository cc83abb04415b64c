// SHA-256 as FIPS 180-4 section 6.2 states it, one 64-byte block at a time.
#include "image/sha256.h"

#include <bit>
#include <fstream>
#include <vector>

#include "image/image_error.h"

namespace shadecheck::image {

namespace {

__extension__ typedef unsigned __int128 Wide;  // exact room for p * 2^96 below

// The constants are defined (FIPS 180-4, 4.2.2 and 5.3.3) as the first 32 bits of the
// fractional parts of the cube roots (K) and square roots (H0) of the first primes;
// they are derived here from that definition, exactly, in integers, rather than typed.
constexpr std::uint32_t firstPrimes(int index) {
    int found = -1;
    for (std::uint32_t n = 2;; ++n) {
        bool prime = true;
        for (std::uint32_t d = 2; d * d <= n; ++d) prime = prime && n % d != 0;
        if (prime && ++found == index) return n;
    }
}

// floor(x^(1/k)) for k = 2 or 3, by bisection.
constexpr Wide integerRoot(Wide x, int k) {
    Wide low = 0, high = Wide{1} << 40;  // (2^40)^2 and (2^40)^3 exceed every x used
    while (low < high) {
        const Wide mid = (low + high + 1) / 2;
        Wide power = mid;
        for (int i = 1; i < k; ++i) power *= mid;
        if (power <= x) low = mid; else high = mid - 1;
    }
    return low;
}

// floor(frac(p^(1/k)) * 2^32) = floor((p * 2^(32k))^(1/k)) mod 2^32.
constexpr std::uint32_t fractionBits(std::uint32_t p, int k) {
    return static_cast<std::uint32_t>(integerRoot(Wide{p} << (32 * k), k));
}

constexpr std::array<std::uint32_t, 64> roundConstants = [] {
    std::array<std::uint32_t, 64> k{};
    for (int i = 0; i < 64; ++i) k[i] = fractionBits(firstPrimes(i), 3);
    return k;
}();

constexpr std::array<std::uint32_t, 8> initialHash = [] {
    std::array<std::uint32_t, 8> h{};
    for (int i = 0; i < 8; ++i) h[i] = fractionBits(firstPrimes(i), 2);
    return h;
}();

static_assert(roundConstants[0] == 0x428a2f98u && initialHash[0] == 0x6a09e667u, "FIPS 180-4 4.2.2 / 5.3.3");

std::uint32_t bigEndian32(const unsigned char* p) {
    return std::uint32_t{p[0]} << 24 | std::uint32_t{p[1]} << 16 | std::uint32_t{p[2]} << 8 | std::uint32_t{p[3]};
}

}  // namespace

Sha256::Sha256() : state(initialHash) {}

void Sha256::compress(const unsigned char* block) {
    using std::rotr;
    std::array<std::uint32_t, 64> w;  // the message schedule, 6.2.2 step 1
    for (int t = 0; t < 16; ++t) w[t] = bigEndian32(block + 4 * t);
    for (int t = 16; t < 64; ++t) {
        const std::uint32_t s0 = rotr(w[t - 15], 7) ^ rotr(w[t - 15], 18) ^ (w[t - 15] >> 3);
        const std::uint32_t s1 = rotr(w[t - 2], 17) ^ rotr(w[t - 2], 19) ^ (w[t - 2] >> 10);
        w[t] = w[t - 16] + s0 + w[t - 7] + s1;
    }
    auto [a, b, c, d, e, f, g, h] = state;
    for (int t = 0; t < 64; ++t) {
        const std::uint32_t sum1 = rotr(e, 6) ^ rotr(e, 11) ^ rotr(e, 25);
        const std::uint32_t choose = (e & f) ^ (~e & g);
        const std::uint32_t t1 = h + sum1 + choose + roundConstants[t] + w[t];
        const std::uint32_t sum0 = rotr(a, 2) ^ rotr(a, 13) ^ rotr(a, 22);
        const std::uint32_t majority = (a & b) ^ (a & c) ^ (b & c);
        const std::uint32_t t2 = sum0 + majority;
        h = g;
        g = f;
        f = e;
        e = d + t1;
        d = c;
        c = b;
        b = a;
        a = t1 + t2;
    }
    const std::array<std::uint32_t, 8> add{a, b, c, d, e, f, g, h};
    for (int i = 0; i < 8; ++i) state[i] += add[i];
}

void Sha256::update(std::span<const unsigned char> bytes) {
    totalBytes += bytes.size();
    std::size_t i = 0;
    while (i < bytes.size()) {
        if (buffered == 0 && bytes.size() - i >= 64) {  // whole blocks straight from the input
            compress(bytes.data() + i);
            i += 64;
            continue;
        }
        const std::size_t take = std::min(bytes.size() - i, 64 - buffered);
        std::copy_n(bytes.data() + i, take, buffer.data() + buffered);
        buffered += take;
        i += take;
        if (buffered == 64) {
            compress(buffer.data());
            buffered = 0;
        }
    }
}

void Sha256::update(std::string_view text) {
    update(std::span(reinterpret_cast<const unsigned char*>(text.data()), text.size()));
}

std::array<std::uint8_t, 32> Sha256::digest() {
    // Padding (5.1.1): a 1 bit, zeros up to 56 mod 64 bytes, the length in bits (64-bit big-endian).
    const std::uint64_t bits = totalBytes * 8;
    const unsigned char one = 0x80;
    update(std::span(&one, 1));
    const unsigned char zero = 0;
    while (buffered != 56) update(std::span(&zero, 1));
    std::array<unsigned char, 8> length;
    for (int i = 0; i < 8; ++i) length[i] = static_cast<unsigned char>(bits >> (56 - 8 * i));
    update(length);
    std::array<std::uint8_t, 32> out;
    for (int i = 0; i < 8; ++i) {
        for (int j = 0; j < 4; ++j) out[4 * i + j] = static_cast<std::uint8_t>(state[i] >> (24 - 8 * j));
    }
    return out;
}

std::string toHex(std::span<const std::uint8_t> digest) {
    static constexpr char digits[] = "0123456789abcdef";
    std::string text;
    for (std::uint8_t byte : digest) {
        text += digits[byte >> 4];
        text += digits[byte & 15];
    }
    return text;
}

std::string sha256Hex(std::string_view text) {
    Sha256 hash;
    hash.update(text);
    return toHex(hash.digest());
}

std::string fileSha256(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw FileError(path, "cannot open the file to hash it");
    Sha256 hash;
    std::vector<char> piece(1 << 16);
    while (in) {
        in.read(piece.data(), static_cast<std::streamsize>(piece.size()));
        hash.update(std::string_view(piece.data(), static_cast<std::size_t>(in.gcount())));
    }
    if (in.bad()) throw FileError(path, "read error while hashing the file");
    return toHex(hash.digest());
}

}  // namespace shadecheck::image
