# Google Benchmark programs. Build type Release; run them by hand, not from ctest.
find_package(benchmark REQUIRED)
# The benchmarks read the shipped catalog.
add_compile_definitions(SHADECHECK_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_executable(bench_raster bench_raster.cpp)
target_link_libraries(bench_raster PRIVATE raster shading benchmark::benchmark)
add_executable(bench_tracer bench_tracer.cpp)
# It times raw rtcIntersect16 on the tracer's own BVH (raytrace/eye_scene.h), so it
# links Embree and TBB itself.
target_link_libraries(bench_tracer PRIVATE raytrace shading embree TBB::tbb benchmark::benchmark)
add_executable(bench_compare bench_compare.cpp)
# It renders the lecture scene for the rows that compare as verify does (issue 18).
target_link_libraries(bench_compare PRIVATE compare report raster raytrace scenes shading benchmark::benchmark)
