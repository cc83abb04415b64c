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
  hw2Vertex=raster/shaders/hw2.vert
  lectureVertex=raster/shaders/lecture.vert
  hw2ReferenceFragment=raster/shaders/hw2_reference.frag
  lectureReferenceFragment=raster/shaders/lecture_reference.frag
)
add_library(raster STATIC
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
  user_program.cpp
  user_pass.cpp
  user_mutants.cpp
)
shadecheck_embed_text(TARGET raster
  HEADER ${CMAKE_CURRENT_BINARY_DIR}/generated/raster/glsl_sources.h
  NAMESPACE shadecheck::raster::glsl DELIMITER glsl
  INCLUDE raster/embedded_source.h SOURCE_STRUCT EmbeddedSource
  FILES ${RASTER_GLSL_FILES})
shadecheck_include_root(TARGET raster COMPONENT raster)
target_include_directories(raster PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
# OSMesa only: linking the system libGL as well turns every gl* call into a no-op.
target_link_libraries(raster PUBLIC scenes image PRIVATE shading PkgConfig::OSMESA)
