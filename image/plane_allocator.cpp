// Channel planes on transparent huge pages (see plane_allocator.h for why).
#include "image/plane_allocator.h"

#include <algorithm>
#include <cstdint>
#include <map>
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

// A mapping of bytes starting on a 2 MiB boundary, whose whole 2 MiB pages are advised
// huge.
static void* hugeMapping(std::size_t bytes) {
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

static void releaseMapping(void* block, std::size_t bytes) noexcept { ::munmap(block, mappedBytes(bytes)); }

#else

// Elsewhere: ordinary memory.
static void* hugeMapping(std::size_t bytes) { return ::operator new(bytes); }
static void releaseMapping(void* block, std::size_t) noexcept { ::operator delete(block); }

#endif

namespace {

constexpr std::size_t smallestPooled = std::size_t{64} << 10;  // below: malloc's own free lists

// Freed planes of 2 MiB and more kept for the next ones of the same size. A run renders
// frame after frame of one size (verify's cases, a sweep's levels, an orbit's frames),
// and memory this process already touched costs no page faults, while fresh memory
// costs ~7 us per 4 KiB page here (PLATFORM_FACTS.md). At most cacheLimit bytes: beyond
// it the blocks kept longest go back to the system.
class PlaneCache {
public:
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
        for (const auto& [old, size] : evicted) releaseMapping(old, size);
        return true;
    }

private:
    std::mutex mutex;
    std::vector<std::pair<void*, std::size_t>> blocks;
    std::size_t held = 0;
};

// Blocks from 64 KiB up to 2 MiB (a 640x480 float plane is 1.2 MiB: too small for huge
// pages of its own) are cut from slabs: 32 MiB huge-page mappings, each holding blocks of
// one size. Measured for 77 MB of 1.2 MB planes, first touch: 220-240 ms on 4 KiB pages
// in every process; on huge pages 130-180 ms when fresh from the host and 6 ms when a
// process freed them a moment before (as ctest's processes do, one after the other).
// A freed block goes back to its slab for the next block of its size; slabs with no
// block in use are unmapped beyond emptyLimit bytes of them.
class SlabPool {
public:
    static constexpr std::size_t slabBytes = std::size_t{32} << 20;
    static constexpr std::size_t emptyLimit = std::size_t{128} << 20;

    void* take(std::size_t bytes) {
        const std::size_t stride = (bytes + alignment - 1) / alignment * alignment;
        const std::lock_guard<std::mutex> lock(mutex);
        // Memory already touched first: a freed block, then the next one of a slab.
        for (auto& [start, slab] : slabs) {
            if (slab.stride == stride && !slab.freed.empty()) {
                void* block = slab.freed.back();
                slab.freed.pop_back();
                use(slab);
                return block;
            }
        }
        for (auto& [start, slab] : slabs) {
            if (slab.stride == stride && slab.cut < slab.capacity) return cut(start, slab);
        }
        void* mapping = hugeMapping(slabBytes);
        Slab slab{stride, slabBytes / stride, 0, 0, {}};
        try {
            slab.freed.reserve(slab.capacity);  // so that give() never allocates
            auto [at, inserted] = slabs.emplace(reinterpret_cast<std::uintptr_t>(mapping), std::move(slab));
            return cut(at->first, at->second);
        } catch (...) {
            releaseMapping(mapping, slabBytes);
            throw;
        }
    }

    void give(void* block) noexcept {
        const std::lock_guard<std::mutex> lock(mutex);
        auto at = std::prev(slabs.upper_bound(reinterpret_cast<std::uintptr_t>(block)));
        Slab& slab = at->second;
        slab.freed.push_back(block);
        if (--slab.live > 0) return;
        if (empty + slabBytes <= emptyLimit) {
            empty += slabBytes;
            return;
        }
        releaseMapping(reinterpret_cast<void*>(at->first), slabBytes);
        slabs.erase(at);
    }

private:
    static constexpr std::size_t alignment = 64;  // a cache line, as wide as any SIMD load
    struct Slab {
        std::size_t stride;
        std::size_t capacity;  // blocks
        std::size_t cut = 0;   // blocks handed out from the slab's start so far
        std::size_t live = 0;  // blocks in use
        std::vector<void*> freed;
    };

    void use(Slab& slab) {
        if (slab.live++ == 0) empty -= slabBytes;
    }
    // A slab is cut only while it has no freed block, so never while it is an empty one.
    void* cut(std::uintptr_t start, Slab& slab) {
        ++slab.live;
        return reinterpret_cast<void*>(start + slab.cut++ * slab.stride);
    }

    std::mutex mutex;
    std::map<std::uintptr_t, Slab> slabs;  // by start address
    std::size_t empty = 0;                 // bytes of slabs with no block in use
};

// Both pools are off under AddressSanitizer, which must see every free to catch a use
// after it: there every block comes fresh and goes back at once.
#if defined(__SANITIZE_ADDRESS__)
constexpr bool poolPlanes = false;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
constexpr bool poolPlanes = false;
#else
constexpr bool poolPlanes = true;
#endif
#else
constexpr bool poolPlanes = true;
#endif

// One of each per process, like malloc's own free lists; never destroyed, so that a
// frame freed by another static's destructor at exit still finds them.
PlaneCache& planeCache() {
    static PlaneCache* cache = new PlaneCache;
    return *cache;
}
SlabPool& slabPool() {
    static SlabPool* pool = new SlabPool;
    return *pool;
}

}  // namespace

void* allocatePlane(std::size_t bytes) {
    if (bytes < smallestPooled || (!poolPlanes && bytes < hugePageBytes)) return ::operator new(bytes);
    if (bytes < hugePageBytes) return slabPool().take(bytes);
    if (poolPlanes) {
        if (void* block = planeCache().take(bytes)) return block;
    }
    return hugeMapping(bytes);
}

void deallocatePlane(void* block, std::size_t bytes) noexcept {
    if (block == nullptr) return;
    if (bytes < smallestPooled || (!poolPlanes && bytes < hugePageBytes)) {
        ::operator delete(block);
        return;
    }
    if (bytes < hugePageBytes) {
        slabPool().give(block);
        return;
    }
    if (poolPlanes) {
        try {
            if (planeCache().keep(block, bytes)) return;
        } catch (...) {  // the cache's own vector could not grow: free the block instead
        }
    }
    releaseMapping(block, bytes);
}

}  // namespace shadecheck::image::detail
