# The Embree ray tracer.
find_package(embree 3 CONFIG REQUIRED)
add_library(raytrace STATIC
  tracer.cpp
)
target_include_directories(raytrace PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(raytrace PUBLIC scenes image PRIVATE shading embree)
