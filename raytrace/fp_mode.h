// Flush-to-zero and denormals-are-zero for the current thread, for one scope.
#pragma once

#if defined(__SSE__) || defined(__x86_64__)
#include <xmmintrin.h>
#endif

namespace shadecheck::raytrace {

// Embree asks for FTZ/DAZ in every thread that traces (denormals make its traversal
// slow, and it warns without them), and the tracer's own float shading must then see
// the same mode in every thread, or a denormal intermediate would round differently
// on a thread that kept them and the output would depend on the thread count. MXCSR
// is per thread, so each unit of parallel work sets it on entry and restores the
// caller's value on exit: TBB workers are shared with whatever else runs in the
// process (tests, the rasterizer's caller), which must not inherit our mode.
// llvmpipe flushes denormals too (PLATFORM_FACTS.md), so this also matches GL.
class ScopedFlushDenormals {
public:
#if defined(__SSE__) || defined(__x86_64__)
    ScopedFlushDenormals() : saved(_mm_getcsr()) { _mm_setcsr(saved | flushToZeroBit | denormalsAreZeroBit); }
    ~ScopedFlushDenormals() { _mm_setcsr(saved); }
#else
    ScopedFlushDenormals() = default;
#endif
    ScopedFlushDenormals(const ScopedFlushDenormals&) = delete;
    ScopedFlushDenormals& operator=(const ScopedFlushDenormals&) = delete;

private:
#if defined(__SSE__) || defined(__x86_64__)
    static constexpr unsigned flushToZeroBit = 0x8000;     // MXCSR.FTZ: denormal results become 0
    static constexpr unsigned denormalsAreZeroBit = 0x0040; // MXCSR.DAZ: denormal inputs read as 0
    unsigned saved;
#endif
};

}  // namespace shadecheck::raytrace
