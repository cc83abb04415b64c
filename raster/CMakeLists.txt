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
  gl_library.cpp
  gl_check.cpp
  gl_object.cpp
  gl_context.cpp
  shader_source.cpp
  program.cpp
  program_cache.cpp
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
# OSMesa is loaded on first use, not linked (raster/gl.h says why): only its headers
# are needed here, and the runtime name of the library found, which dlopen takes
# (libOSMesa.so.8: the name the runtime package installs, not the development symlink).
find_library(OSMESA_LIBRARY_FILE NAMES ${OSMESA_LIBRARIES} HINTS ${OSMESA_LIBRARY_DIRS} REQUIRED)
file(REAL_PATH "${OSMESA_LIBRARY_FILE}" osmesa_real_file)
get_filename_component(osmesa_real_name "${osmesa_real_file}" NAME)
if(NOT osmesa_real_name MATCHES "^(lib[^.]+\\.so\\.[0-9]+)")
  message(FATAL_ERROR "cannot tell the runtime name of ${osmesa_real_file}")
endif()
target_compile_definitions(raster PRIVATE SHADECHECK_OSMESA_LIBRARY="${CMAKE_MATCH_1}")
target_include_directories(raster PRIVATE ${OSMESA_INCLUDE_DIRS})
target_link_libraries(raster PUBLIC scenes image PRIVATE shading ${CMAKE_DL_LIBS})
if(SHADECHECK_SANITIZE OR SHADECHECK_FUZZ)
  # Builds with AddressSanitizer (the sanitizer suite, the fuzzers) link it as well, so
  # that it is loaded before any thread starts (dlopen then returns it): loaded later,
  # beside the tracer's threads, LeakSanitizer's exit scan crashed ("Tracer caught signal
  # 11") in 4 of the ~1400 processes of a loaded sanitizer run; linked, it never did.
  target_link_libraries(raster PRIVATE "-Wl,--push-state,--no-as-needed" PkgConfig::OSMESA "-Wl,--pop-state")
endif()
