# The GL pipeline: OSMesa context, GLSL programs per shading mode, float render targets.
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)

# The shaders are compiled from the files in the tree: this step embeds them (the
# shared formula file shading/blinn_phong.glsl first of all) into a generated header
# as raw strings, and reruns whenever one of them changes. name=path, path relative to
# the project root; the names are the constants of namespace shadecheck::raster::glsl.
set(RASTER_GLSL_FILES
  blinnPhong=shading/blinn_phong.glsl
  uniforms=raster/shaders/uniforms.glsl
  lighting=raster/shaders/lighting.glsl
  interface=raster/shaders/interface.glsl
  surfaceVertex=raster/shaders/surface.vert
  surfaceFragment=raster/shaders/surface.frag
  baselineVertex=raster/shaders/baseline.vert
  baselineFragment=raster/shaders/baseline.frag
  fullscreenVertex=raster/shaders/fullscreen.vert
  probeFragment=raster/shaders/probe.frag
)
set(RASTER_GLSL_DEPENDS)
foreach(entry IN LISTS RASTER_GLSL_FILES)
  string(REGEX REPLACE "^[^=]*=" "" path "${entry}")
  list(APPEND RASTER_GLSL_DEPENDS "${PROJECT_SOURCE_DIR}/${path}")
endforeach()
set(RASTER_GLSL_HEADER "${CMAKE_CURRENT_BINARY_DIR}/generated/raster/glsl_sources.h")
# The list travels to the script joined by "|" (a ";" would split the argument).
string(REPLACE ";" "|" RASTER_GLSL_FILES_ARG "${RASTER_GLSL_FILES}")
# The script rewrites the header only when its text changes (so nothing recompiles
# for a comment-free touch); the stamp records that the step ran, so it runs only
# after one of its inputs changed.
set(RASTER_GLSL_STAMP "${CMAKE_CURRENT_BINARY_DIR}/glsl_sources.stamp")
add_custom_command(
  OUTPUT "${RASTER_GLSL_STAMP}"
  BYPRODUCTS "${RASTER_GLSL_HEADER}"
  COMMAND ${CMAKE_COMMAND} -DOUTPUT=${RASTER_GLSL_HEADER} -DROOT=${PROJECT_SOURCE_DIR}
          "-DFILES=${RASTER_GLSL_FILES_ARG}" -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_glsl.cmake
  COMMAND ${CMAKE_COMMAND} -E touch "${RASTER_GLSL_STAMP}"
  DEPENDS ${RASTER_GLSL_DEPENDS} ${CMAKE_CURRENT_SOURCE_DIR}/embed_glsl.cmake
  COMMENT "Embedding the GLSL sources into raster/glsl_sources.h"
  VERBATIM)

add_library(raster STATIC
  ${RASTER_GLSL_STAMP}
  gl_check.cpp
  gl_object.cpp
  gl_context.cpp
  shader_source.cpp
  program.cpp
  uniform_layout.cpp
  render_targets.cpp
  aov_targets.cpp
  scene_buffers.cpp
  raster_renderer.cpp
  formula_probe.cpp
  mutation.cpp
)
target_include_directories(raster PUBLIC ${PROJECT_SOURCE_DIR} PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
# OSMesa only: linking the system libGL as well turns every gl* call into a no-op.
target_link_libraries(raster PUBLIC scenes image PRIVATE shading PkgConfig::OSMESA)
