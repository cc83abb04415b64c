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
