// Channel planes on transparent huge pages (see plane_allocator.h for why).
#include "image/plane_allocator.h"

#include <cstdint>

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

void* allocatePlane(std::size_t bytes) {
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

void deallocatePlane(void* block, std::size_t bytes) noexcept {
    if (block == nullptr) return;
    if (bytes < hugePageBytes) {
        ::operator delete(block);
        return;
    }
    ::munmap(block, mappedBytes(bytes));
}

#else

// Elsewhere: ordinary memory.
void* allocatePlane(std::size_t bytes) { return ::operator new(bytes); }
void deallocatePlane(void* block, std::size_t) noexcept { ::operator delete(block); }

#endif

}  // namespace shadecheck::image::detail
