# One libFuzzer target per input format (scripts/fuzz builds and runs them):
#   fuzz_scene  the scene language (scenes/parser.h)
#   fuzz_obj    OBJ meshes (scenes/obj_loader.h)
#   fuzz_image  EXR, PNG and JPEG (image/png_io.h readImage, which tells them apart by
#               magic number; its seed corpus holds all three)
#   fuzz_pipeline  a scene through verify at 16x12: both engines, compare, built-in gates
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "SHADECHECK_FUZZ needs clang (libFuzzer): configure with CXX=clang++-14")
endif()
foreach(target fuzz_scene fuzz_obj fuzz_image fuzz_pipeline)
  add_executable(${target} ${target}.cpp)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
endforeach()
target_link_libraries(fuzz_scene PRIVATE scenes)
target_link_libraries(fuzz_obj PRIVATE scenes)
target_link_libraries(fuzz_image PRIVATE image)
target_link_libraries(fuzz_pipeline PRIVATE verify raytrace)
