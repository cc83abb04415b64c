// A packet's 16 lanes as structures of arrays: the form in which GCC vectorizes a loop
// over the lanes (a vec3 per lane, as an array of structs, it does not).
#pragma once

#include <cstdint>

#include <glm/glm.hpp>

namespace shadecheck::raytrace {

// The packet loops are compiled for AVX-512, AVX2 and baseline x86-64 and picked at load
// time: every lane computes the same IEEE operations whichever runs (no FMA), so the
// three give the same bits (shade.cpp). GCC only: clang 14, which builds the fuzzing
// targets (scripts/fuzz), emits no resolver for a clone set defined in one file and
// called from another, nor takes flatten beside it; there each loop is built once.
#if defined(__clang__)
#define SHADECHECK_LANE_CLONES
#else
#define SHADECHECK_LANE_CLONES [[gnu::target_clones("avx512f", "avx2", "default")]]
#endif

// Rays travel in packets of 16 (rtcIntersect16): 4 x 4 neighbouring pixels.
inline constexpr int packetLanes = 16;

// One vec3 per lane, a component at a time.
struct LaneVectors {
    alignas(64) float x[packetLanes];
    alignas(64) float y[packetLanes];
    alignas(64) float z[packetLanes];
    glm::vec3 at(int i) const { return {x[i], y[i], z[i]}; }
    void set(int i, glm::vec3 v) {
        x[i] = v.x;
        y[i] = v.y;
        z[i] = v.z;
    }
    const float* component(int c) const { return c == 0 ? x : (c == 1 ? y : z); }
};

// A yes/no per lane, 32 bits wide like the floats it selects between (a bool array
// makes GCC give up on the loop): 0 = no, anything else yes.
struct LaneMask {
    alignas(64) std::int32_t on[packetLanes];
};

// c ? a : b, a component at a time: GCC if-converts a selection of floats, not of a
// whole vec3 (that stays a branch, and the loop does not vectorize).
inline glm::vec3 select(bool c, glm::vec3 a, glm::vec3 b) {
    return {c ? a.x : b.x, c ? a.y : b.y, c ? a.z : b.z};
}

}  // namespace shadecheck::raytrace
