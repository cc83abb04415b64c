# Frames of named float channels, EXR and PNG/JPEG in and out.
add_library(image STATIC
  frame.cpp
  file_access.cpp
  exr_io.cpp
  png_io.cpp
)
target_include_directories(image PUBLIC ${PROJECT_SOURCE_DIR})
# PUBLIC although image's headers expose neither library: the tests write their own
# HALF EXRs and JPEGs with OpenEXR and stb to check the readers, and tests/ links only
# `image`. OpenEXR's headers need the Imath include path, which only its target gives.
target_link_libraries(image PUBLIC OpenEXR::OpenEXR PkgConfig::STB)
