cmake_minimum_required(VERSION 3.25)
project(shadecheck VERSION 0.1.0 DESCRIPTION "Rasterizer-vs-ray-tracer shading verification" LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(SHADECHECK_WERROR "Treat compiler warnings as errors (CI turns this on)" OFF)
option(SHADECHECK_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(SHADECHECK_TESTS "Build the GoogleTest suite" ON)
# libFuzzer targets for every input format and for the whole pipeline (tests/fuzz/);
# clang only, built by scripts/fuzz into its own folder: the libraries and the targets,
# instrumented, and no command, tests or benchmarks.
option(SHADECHECK_FUZZ "Build the libFuzzer targets of the readers and of the pipeline (clang)" OFF)

# Pinned floating-point flags. The two engines are compared to a few ulp, so the C++
# side must compute exactly what its source says: GCC contracts a*b+c into an FMA
# whenever the target has one (even in ISO mode), which changed about 20% of results
# in a probe, so contraction is off. No -ffast-math anywhere: it would let the
# compiler reassociate sums and drop NaN/Inf checks that the stress tests rely on.
add_compile_options(-Wall -Wextra -Wpedantic -ffp-contract=off -fno-fast-math)
if(SHADECHECK_WERROR)
  add_compile_options(-Werror)
endif()

# The instruction set. x86-64-v3 (AVX2, FMA, BMI2) lets the compiler vectorize compare's
# mask and plane loops eight floats wide instead of four (README, "Instruction set", has
# the measured gain). The figures are the same bits either way: nothing is contracted
# (above), and a vector lane rounds as a scalar does. "auto" takes x86-64-v3 when the
# machine that builds can run it, else the compiler's default; "default" builds for
# any x86-64; any other value is passed as -march=VALUE.
set(SHADECHECK_ISA "auto" CACHE STRING "Instruction set: auto, default, or a -march value such as x86-64-v3")
set(isa "${SHADECHECK_ISA}")
if(isa STREQUAL "auto")
  set(isa "default")
  if(CMAKE_SYSTEM_PROCESSOR MATCHES "^(x86_64|AMD64)$" AND NOT CMAKE_CROSSCOMPILING)
    include(CheckCXXSourceRuns)
    set(CMAKE_REQUIRED_FLAGS "-march=x86-64-v3")
    # clang 14 knows no "x86-64-v3" feature name: its four defining features instead.
    check_cxx_source_runs([[
      int main() {
        __builtin_cpu_init();
      #if defined(__clang__)
        return __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma") &&
               __builtin_cpu_supports("bmi") && __builtin_cpu_supports("bmi2") ? 0 : 1;
      #else
        return __builtin_cpu_supports("x86-64-v3") ? 0 : 1;
      #endif
      }]] SHADECHECK_BUILDER_RUNS_X86_64_V3)
    unset(CMAKE_REQUIRED_FLAGS)
    if(SHADECHECK_BUILDER_RUNS_X86_64_V3)
      set(isa "x86-64-v3")
    endif()
  endif()
endif()
if(NOT isa STREQUAL "default")
  add_compile_options(-march=${isa})
endif()
message(STATUS "shadecheck: instruction set ${isa} (SHADECHECK_ISA=${SHADECHECK_ISA})")
# GCC 12 reports a false -Wrestrict inside std::string's operator+ at -O2 (GCC bug
# 105329, fixed in 13); it fires on ordinary message building, so it is off there.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  add_compile_options(-Wno-restrict)
endif()
if(SHADECHECK_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  # ASan's instrumentation makes GCC 12's -Wmaybe-uninitialized fire inside libstdc++
  # (std::regex, std::function); the Release build keeps the warning.
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    add_compile_options(-Wno-maybe-uninitialized)
  endif()
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(glm CONFIG REQUIRED)
find_package(OpenEXR CONFIG REQUIRED)
find_package(CLI11 CONFIG REQUIRED)
find_package(nlohmann_json CONFIG REQUIRED)
find_package(tinyobjloader CONFIG REQUIRED)
find_package(ZLIB REQUIRED)
# Found here, not in raytrace/: the benchmark and the packet tests link them too.
find_package(embree 3 CONFIG REQUIRED)
find_package(TBB CONFIG REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)
# image/exr_io.cpp inflates ZIP chunks with libdeflate: 2-3x zlib's speed on whole buffers.
pkg_check_modules(LIBDEFLATE REQUIRED IMPORTED_TARGET libdeflate)

include(scripts/embed_text.cmake)
include(scripts/include_roots.cmake)
add_subdirectory(shading)
if(SHADECHECK_FUZZ)
  # Untrusted bytes reach the readers, and through a scene every stage after them
  # (fuzz_pipeline): the fuzzer's coverage and sanitizer instrumentation goes on every
  # library and on the targets; the command, tests and benchmarks are not built.
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
  add_subdirectory(scenes)
  add_subdirectory(image)
  add_subdirectory(raster)
  add_subdirectory(raytrace)
  add_subdirectory(compare)
  add_subdirectory(report)
  add_subdirectory(verify)
  add_subdirectory(tests/fuzz)
  return()
endif()
add_subdirectory(scenes)
add_subdirectory(image)
add_subdirectory(raster)
add_subdirectory(raytrace)
add_subdirectory(compare)
add_subdirectory(report)
add_subdirectory(verify)
add_subdirectory(cli)
add_subdirectory(bench)
include(scripts/install.cmake)

if(SHADECHECK_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
