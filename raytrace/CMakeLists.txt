# The Embree ray tracer.
find_package(embree 3 CONFIG REQUIRED)
find_package(TBB CONFIG REQUIRED)
add_library(raytrace STATIC
  aov_strip.cpp
  block_tracer.cpp
  camera_rays.cpp
  ellipsoid.cpp
  embree_device.cpp
  eye_scene.cpp
  frame_loop.cpp
  lights.cpp
  ray_check.cpp
  shade.cpp
  surface.cpp
  tracer.cpp
)
target_include_directories(raytrace PUBLIC ${PROJECT_SOURCE_DIR})
# The loops over a packet's lanes (the shared formulas in shade.cpp, the surface
# points, the camera rays, the AOV samples) vectorize only if GCC may evaluate both
# sides of a selection (-fno-trapping-math: no FP exception is ever trapped or read
# here) and inline sqrt without the errno call (-fno-math-errno). Neither flag changes
# any value (unlike -ffast-math); see shade.cpp.
set_source_files_properties(block_tracer.cpp camera_rays.cpp shade.cpp surface.cpp
  PROPERTIES COMPILE_OPTIONS "-fno-trapping-math;-fno-math-errno")
# embree and TBB are public: eye_scene.h and ellipsoid.h expose Embree handles, which
# the benchmark uses to time raw rtcIntersect16 on the tracer's own BVH and rays, over
# the same TBB tiling as the frame loop.
target_link_libraries(raytrace PUBLIC scenes image embree TBB::tbb PRIVATE shading)
# Every ray is checked before each Embree call in Debug builds (no NDEBUG) and in the
# sanitizer build, which is RelWithDebInfo (NDEBUG set): raytrace/ray_check.h. Public,
# so that tests of the check see it as the library does.
if(SHADECHECK_SANITIZE)
  target_compile_definitions(raytrace PUBLIC SHADECHECK_CHECK_RAYS)
endif()
