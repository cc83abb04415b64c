# The Embree ray tracer.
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
  ray_patch_newton.cpp
  teapot_surface.cpp
  teapot_geometry.cpp
  tracer.cpp
  vertex_shades.cpp
)
shadecheck_include_root(TARGET raytrace COMPONENT raytrace)
# The loops over a packet's lanes (the shared formulas in shade.cpp, the surface
# points, the camera rays, the AOV samples) vectorize only if GCC may evaluate both
# sides of a selection (-fno-trapping-math: no FP exception is ever trapped or read
# here) and inline sqrt without the errno call (-fno-math-errno). Neither flag changes
# any value (unlike -ffast-math); see shade.cpp.
set_source_files_properties(block_tracer.cpp camera_rays.cpp shade.cpp surface.cpp
  PROPERTIES COMPILE_OPTIONS "-fno-trapping-math;-fno-math-errno")
# The public header (tracer.h) needs scenes and image only. Embree and TBB stay private:
# the programs that reach into the tracer's internals (bench_tracer times raw
# rtcIntersect16 on its BVH; the packet tests) link them themselves.
target_link_libraries(raytrace PUBLIC scenes image PRIVATE embree TBB::tbb shading)
# Every ray is checked before each Embree call in Debug builds (no NDEBUG) and in the
# sanitizer and fuzzing builds, which are RelWithDebInfo (NDEBUG set): raytrace/ray_check.h. Public,
# so that tests of the check see it as the library does.
if(SHADECHECK_SANITIZE OR SHADECHECK_FUZZ)
  target_compile_definitions(raytrace PUBLIC SHADECHECK_CHECK_RAYS)
endif()
