# Frames of named float channels, EXR and PNG/JPEG in and out.
add_library(image STATIC
  frame.cpp
  plane_allocator.cpp
  file_access.cpp
  output_set.cpp
  exr_io.cpp
  png_io.cpp
  image_shape.cpp
  aov.cpp
  colormap.cpp
)
shadecheck_include_root(TARGET image COMPONENT image)
target_link_libraries(image PRIVATE OpenEXR::OpenEXR PkgConfig::STB)
target_link_libraries(image PRIVATE OpenEXR::OpenEXRCore ZLIB::ZLIB)  # exr_io.cpp: scanline files through OpenEXRCore
