// Channel planes on transparent huge pages (see plane_allocator.h for why).
#include "image/plane_allocator.h"

#include <cstdint>
#include <mutex>
#include <utility>
#include <vector>

#if defined(__linux__)
#include <sys/mman.h>
#include <unistd.h>
#endif

namespace shadecheck::image::detail {

#if defined(__linux__)

namespace {

std::size_t pageBytes() {
    static const std::size_t size = [] {
        long page = ::sysconf(_SC_PAGESIZE);
        return page > 0 ? static_cast<std::size_t>(page) : std::size_t{4096};
    }();
    return size;
}

// The mapping's length: bytes rounded up to whole (small) pages.
std::size_t mappedBytes(std::size_t bytes) {
    return (bytes + pageBytes() - 1) / pageBytes() * pageBytes();
}

}  // namespace

static void* freshPlane(std::size_t bytes) {
    if (bytes < hugePageBytes) return ::operator new(bytes);
    if (bytes > static_cast<std::size_t>(-1) - 2 * hugePageBytes) throw std::bad_alloc();
    // Map a huge page more than needed and cut off the unaligned head and the excess
    // tail, so that the block starts on a 2 MiB boundary and every whole 2 MiB of it can
    // be one huge page. (Kernels since 6.7 align large mappings themselves; older ones
    // do not.)
    const std::size_t length = mappedBytes(bytes);
    const std::size_t mapped = length + hugePageBytes;
    void* raw = ::mmap(nullptr, mapped, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
    if (raw == MAP_FAILED) throw std::bad_alloc();
    const auto start = reinterpret_cast<std::uintptr_t>(raw);
    const std::uintptr_t aligned = (start + hugePageBytes - 1) / hugePageBytes * hugePageBytes;
    const std::size_t head = aligned - start;
    if (head > 0) ::munmap(raw, head);
    ::munmap(reinterpret_cast<void*>(aligned + length), mapped - head - length);
    void* block = reinterpret_cast<void*>(aligned);
    // Only the whole huge pages: a partial one at the end stays on small pages, so that
    // a plane of 2.1 MiB does not hold 4 MiB. Advice only: it fails harmlessly where
    // transparent huge pages are compiled out.
    ::madvise(block, bytes / hugePageBytes * hugePageBytes, MADV_HUGEPAGE);
    return block;
}

static void releasePlane(void* block, std::size_t bytes) noexcept {
    if (bytes < hugePageBytes) {
        ::operator delete(block);
        return;
    }
    ::munmap(block, mappedBytes(bytes));
}

#else

// Elsewhere: ordinary memory.
static static void* freshPlane(std::size_t bytes) { return ::operator new(bytes); }
static void releasePlane(void* block, std::size_t) noexcept { ::operator delete(block); }

#endif

namespace {

// Freed planes kept for the next ones of the same size. A run renders frame after frame
// of one size (verify's cases, a sweep's levels, an orbit's frames), and memory this
// process already touched costs no page faults, while fresh memory costs ~7 us per
// 4 KiB page here (PLATFORM_FACTS.md): a 640x480 render frame of 30 planes was 60-100 ms
// of faults per case before this. At most cacheLimit bytes: beyond it the blocks kept
// longest go back to the system.
// Off under AddressSanitizer, which must see every free to catch a use after it.
class PlaneCache {
public:
    static constexpr std::size_t smallestCached = std::size_t{64} << 10;  // below: malloc's own free lists
    static constexpr std::size_t cacheLimit = std::size_t{512} << 20;

    void* take(std::size_t bytes) {
        const std::lock_guard<std::mutex> lock(mutex);
        for (std::size_t i = blocks.size(); i-- > 0;) {  // the most recently freed first
            if (blocks[i].second != bytes) continue;
            void* block = blocks[i].first;
            blocks.erase(blocks.begin() + static_cast<std::ptrdiff_t>(i));
            held -= bytes;
            return block;
        }
        return nullptr;
    }

    // Keeps the block, giving back the longest-kept ones beyond cacheLimit; false when
    // the block alone is larger than that (the caller releases it).
    bool keep(void* block, std::size_t bytes) {
        if (bytes > cacheLimit) return false;
        std::vector<std::pair<void*, std::size_t>> evicted;
        {
            const std::lock_guard<std::mutex> lock(mutex);
            std::size_t drop = 0;
            while (held + bytes > cacheLimit) held -= blocks[drop++].second;
            evicted.assign(blocks.begin(), blocks.begin() + static_cast<std::ptrdiff_t>(drop));
            blocks.erase(blocks.begin(), blocks.begin() + static_cast<std::ptrdiff_t>(drop));
            blocks.emplace_back(block, bytes);
            held += bytes;
        }
        for (const auto& [old, size] : evicted) releasePlane(old, size);
        return true;
    }

private:
    std::mutex mutex;
    std::vector<std::pair<void*, std::size_t>> blocks;
    std::size_t held = 0;
};

#if defined(__SANITIZE_ADDRESS__)
constexpr bool cachePlanes = false;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
constexpr bool cachePlanes = false;
#else
constexpr bool cachePlanes = true;
#endif
#else
constexpr bool cachePlanes = true;
#endif

PlaneCache& planeCache() {
    // One per process, like malloc's own free lists; never destroyed, so that a frame
    // freed by another static's destructor at exit still finds it.
    static PlaneCache* cache = new PlaneCache;
    return *cache;
}

}  // namespace

void* allocatePlane(std::size_t bytes) {
    if (cachePlanes && bytes >= PlaneCache::smallestCached) {
        if (void* block = planeCache().take(bytes)) return block;
    }
    return freshPlane(bytes);
}

void deallocatePlane(void* block, std::size_t bytes) noexcept {
    if (block == nullptr) return;
    if (cachePlanes && bytes >= PlaneCache::smallestCached) {
        try {
            if (planeCache().keep(block, bytes)) return;
        } catch (...) {  // the cache's own vector could not grow: free the block instead
        }
    }
    releasePlane(block, bytes);
}

}  // namespace shadecheck::image::detail
