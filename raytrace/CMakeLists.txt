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
  shade.cpp
  surface.cpp
  tracer.cpp
)
target_include_directories(raytrace PUBLIC ${PROJECT_SOURCE_DIR})
# embree and TBB are public: eye_scene.h and ellipsoid.h expose Embree handles, which
# the benchmark uses to time raw rtcIntersect16 on the tracer's own BVH and rays, over
# the same TBB tiling as the frame loop.
target_link_libraries(raytrace PUBLIC scenes image embree TBB::tbb PRIVATE shading)
