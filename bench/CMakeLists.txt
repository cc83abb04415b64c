# Google Benchmark programs. Build type Release; run them by hand, not from ctest.
find_package(benchmark REQUIRED)
# The benchmarks read the shipped catalog.
add_compile_definitions(SHADECHECK_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_executable(bench_raster bench_raster.cpp)
target_link_libraries(bench_raster PRIVATE raster shading benchmark::benchmark)
add_executable(bench_tracer bench_tracer.cpp)
target_link_libraries(bench_tracer PRIVATE raytrace shading benchmark::benchmark)
add_executable(bench_compare bench_compare.cpp)
target_link_libraries(bench_compare PRIVATE compare benchmark::benchmark)

# The accuracy-vs-time sweep's timing harness, a library: `shadecheck sweep` (cli/) runs
# it, so it must not depend on Google Benchmark.
add_library(sweep STATIC sweep/sweep.cpp sweep/highlight_law.cpp sweep/light_orbit.cpp)
target_include_directories(sweep PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(sweep PUBLIC compare scenes PRIVATE raster raytrace image nlohmann_json::nlohmann_json)
