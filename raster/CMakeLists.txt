# The GL pipeline: OSMesa context, GLSL programs per shading mode, float render targets.
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
add_library(raster STATIC
  raster_renderer.cpp
)
target_include_directories(raster PUBLIC ${PROJECT_SOURCE_DIR})
# OSMesa only: linking the system libGL as well turns every gl* call into a no-op.
target_link_libraries(raster PUBLIC scenes image PRIVATE shading PkgConfig::OSMESA)
