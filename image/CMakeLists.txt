# Frames of named float channels, EXR and PNG/JPEG in and out; the provenance record
# (here, the lowest installed library, so that report/ writes it knowing no engine) and
# the SHA-256 it hashes files with.
add_library(image STATIC
  frame.cpp
  plane_allocator.cpp
  file_access.cpp
  output_set.cpp
  exr_io.cpp
  png_io.cpp
  zlib_stream.cpp
  image_shape.cpp
  aov.cpp
  colormap.cpp
  sha256.cpp
  provenance.cpp
)
shadecheck_include_root(TARGET image COMPONENT image)
target_link_libraries(image PRIVATE OpenEXR::OpenEXR PkgConfig::STB)
# exr_io.cpp: scanline files through OpenEXRCore, their ZIP chunks inflated by libdeflate;
# zlib_stream.cpp: the zlib streams of PNGs and the report's blobs, made by it
target_link_libraries(image PRIVATE OpenEXR::OpenEXRCore PkgConfig::LIBDEFLATE)

# The build's facts for the provenance record (provenance.cpp), regenerated at every
# build so that the commit is current (scripts/build_facts.cmake). The flags are those
# every target compiles with: the build type's and the project's compile options.
string(TOUPPER "${CMAKE_BUILD_TYPE}" build_type_upper)
get_directory_property(project_options COMPILE_OPTIONS)
list(JOIN project_options " " project_options)
set(build_facts_header ${CMAKE_CURRENT_BINARY_DIR}/generated/image/build_facts.h)
add_custom_target(build_facts
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DOUTPUT=${build_facts_header}
          -DVERSION=${PROJECT_VERSION} "-DCOMPILER=${CMAKE_CXX_COMPILER_ID} ${CMAKE_CXX_COMPILER_VERSION}"
          -DBUILD_TYPE=${CMAKE_BUILD_TYPE}
          "-DFLAGS=${CMAKE_CXX_FLAGS} ${CMAKE_CXX_FLAGS_${build_type_upper}} ${project_options}"
          -P ${PROJECT_SOURCE_DIR}/scripts/build_facts.cmake
  BYPRODUCTS ${build_facts_header}
  COMMENT "build facts (version, commit, compiler, flags)"
  VERBATIM)
add_dependencies(image build_facts)
target_include_directories(image PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
