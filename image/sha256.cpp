// SHA-256 as FIPS 180-4 section 6.2 states it, one 64-byte block at a time.
#include "image/sha256.h"

#include <bit>
#include <fstream>
#include <vector>

#include "image/image_error.h"

#if defined(__x86_64__)
#include <cpuid.h>
#include <immintrin.h>
#endif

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

namespace sha256_detail {

void compressPortable(State& state, const unsigned char* block) {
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
    const State add{a, b, c, d, e, f, g, h};
    for (int i = 0; i < 8; ++i) state[i] += add[i];
}

#if defined(__x86_64__)
bool shaExtensionsAvailable() {
    unsigned a = 0, b = 0, c = 0, d = 0;
    if (!__get_cpuid_count(7, 0, &a, &b, &c, &d)) return false;
    const bool sha = (b >> 29) & 1;  // CPUID.(EAX=7,ECX=0):EBX.SHA[bit 29]
    if (!__get_cpuid(1, &a, &b, &c, &d)) return false;
    const bool ssse3 = (c >> 9) & 1, sse41 = (c >> 19) & 1;
    return sha && ssse3 && sse41;
}

// Intel's SHA extensions do two rounds per SHA256RNDS2, on the state split as ABEF and
// CDGH (elements high to low); after two rounds the old ABEF is the new CDGH, so the
// two registers swap roles each call. SHA256MSG1/MSG2 extend the schedule four words
// at a time: W[t] = W[t-16] + s0(W[t-15]) + W[t-7] + s1(W[t-2]).
__attribute__((target("sha,ssse3,sse4.1"))) void compressWithShaExtensions(State& state, const unsigned char* block) {
    const __m128i byteSwap = _mm_set_epi8(12, 13, 14, 15, 8, 9, 10, 11, 4, 5, 6, 7, 0, 1, 2, 3);
    __m128i abef = _mm_set_epi32(static_cast<int>(state[0]), static_cast<int>(state[1]),
                                 static_cast<int>(state[4]), static_cast<int>(state[5]));
    __m128i cdgh = _mm_set_epi32(static_cast<int>(state[2]), static_cast<int>(state[3]),
                                 static_cast<int>(state[6]), static_cast<int>(state[7]));
    const __m128i abefBefore = abef, cdghBefore = cdgh;
    __m128i w[16];  // w[i] holds W[4i .. 4i+3], element 0 the first
    for (int i = 0; i < 4; ++i) {
        w[i] = _mm_shuffle_epi8(_mm_loadu_si128(reinterpret_cast<const __m128i*>(block + 16 * i)), byteSwap);
    }
    for (int i = 4; i < 16; ++i) {
        const __m128i partial = _mm_add_epi32(_mm_sha256msg1_epu32(w[i - 4], w[i - 3]),
                                              _mm_alignr_epi8(w[i - 1], w[i - 2], 4));  // + W[4i-7 .. 4i-4]
        w[i] = _mm_sha256msg2_epu32(partial, w[i - 1]);
    }
    for (int i = 0; i < 16; ++i) {
        const __m128i k = _mm_loadu_si128(reinterpret_cast<const __m128i*>(roundConstants.data() + 4 * i));
        const __m128i wk = _mm_add_epi32(w[i], k);
        cdgh = _mm_sha256rnds2_epu32(cdgh, abef, wk);                          // rounds 4i, 4i+1
        abef = _mm_sha256rnds2_epu32(abef, cdgh, _mm_shuffle_epi32(wk, 0x0E));  // rounds 4i+2, 4i+3
    }
    abef = _mm_add_epi32(abef, abefBefore);
    cdgh = _mm_add_epi32(cdgh, cdghBefore);
    std::array<std::uint32_t, 4> x, y;  // elements low to high: F E B A, H G D C
    _mm_storeu_si128(reinterpret_cast<__m128i*>(x.data()), abef);
    _mm_storeu_si128(reinterpret_cast<__m128i*>(y.data()), cdgh);
    state = {x[3], x[2], y[3], y[2], x[1], x[0], y[1], y[0]};
}
#else
bool shaExtensionsAvailable() { return false; }
void compressWithShaExtensions(State& state, const unsigned char* block) { compressPortable(state, block); }
#endif

}  // namespace sha256_detail

namespace {

// Decided once per process: the bits are the same either way (tests/test_sha256.cpp).
void compress(sha256_detail::State& state, const unsigned char* block) {
    static const bool fast = sha256_detail::shaExtensionsAvailable();
    if (fast) {
        sha256_detail::compressWithShaExtensions(state, block);
    } else {
        sha256_detail::compressPortable(state, block);
    }
}

}  // namespace

Sha256::Sha256() : state(initialHash) {}

void Sha256::update(std::span<const unsigned char> bytes) {
    totalBytes += bytes.size();
    std::size_t i = 0;
    while (i < bytes.size()) {
        if (buffered == 0 && bytes.size() - i >= 64) {  // whole blocks straight from the input
            compress(state, bytes.data() + i);
            i += 64;
            continue;
        }
        const std::size_t take = std::min(bytes.size() - i, 64 - buffered);
        std::copy_n(bytes.data() + i, take, buffer.data() + buffered);
        buffered += take;
        i += take;
        if (buffered == 64) {
            compress(state, buffer.data());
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
