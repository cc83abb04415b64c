// The allocator of Frame's channel planes: large planes on transparent huge pages.
#pragma once

#include <cstddef>
#include <new>
#include <type_traits>

namespace shadecheck::image {

namespace detail {

inline constexpr std::size_t hugePageBytes = std::size_t{2} << 20;

// Blocks of at least hugePageBytes come from their own anonymous mapping, aligned to
// 2 MiB, whose whole 2 MiB pages are marked MADV_HUGEPAGE; blocks of 64 KiB and more are
// cut from such mappings of 32 MiB (slabs); smaller ones come from operator new. Why: on
// these VMs first touching memory is slow (each 4 KiB page costs the guest kernel a
// fault and, for memory the host has taken back, the host one too). Measured for a 94 MB
// frame: 280-380 ms on 4 KiB pages against 170-230 ms on huge pages when the memory comes
// fresh from the host, and about 9 ms when a process freed it a moment before (as between
// a sweep's frames, or ctest's processes). Where transparent huge pages are off (the
// kernel setting "never") the mappings simply stay on 4 KiB pages.
// Freed blocks of 64 KiB and more are kept (up to 512 MiB) for the next block of the same
// size, which then costs no faults at all (plane_allocator.cpp); a recycled
// block holds what its last owner wrote, so addChannelForOverwrite's pixels are as
// unspecified as ever. Throws std::bad_alloc when the memory cannot be had.
void* allocatePlane(std::size_t bytes);
void deallocatePlane(void* block, std::size_t bytes) noexcept;

}  // namespace detail

// A stateless std::allocator replacement for std::vector<float, PlaneAllocator<float>>.
template <typename T>
struct PlaneAllocator {
    using value_type = T;

    PlaneAllocator() = default;
    template <typename U>
    PlaneAllocator(const PlaneAllocator<U>&) noexcept {}

    T* allocate(std::size_t n) {
        if (n > static_cast<std::size_t>(-1) / sizeof(T)) throw std::bad_array_new_length();
        return static_cast<T*>(detail::allocatePlane(n * sizeof(T)));
    }
    void deallocate(T* block, std::size_t n) noexcept {
        detail::deallocatePlane(block, n * sizeof(T));
    }

    // Default-initializes, as `new U` does: a float is left unwritten, so a
    // vector<float, PlaneAllocator<float>>(n) costs no pass over its memory. Only
    // Frame::addChannelForOverwrite makes such vectors; constructing with a value
    // (vector(n, fill), copies) goes through std::allocator_traits' default.
    template <typename U>
    void construct(U* at) noexcept(std::is_nothrow_default_constructible_v<U>) {
        ::new (static_cast<void*>(at)) U;
    }

    friend bool operator==(const PlaneAllocator&, const PlaneAllocator&) { return true; }
};

}  // namespace shadecheck::image
