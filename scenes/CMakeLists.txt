# Scene model, the CSE167 scene-language parser and tessellation.
add_library(scenes STATIC
  scene.cpp
  parser.cpp
  lexer.cpp
  dialect.cpp
  command_reader.cpp
  camera.cpp
  float_checks.cpp
  light_order.cpp
  expect.cpp
  tessellation.cpp
  teapot.cpp
  teapot_patches.cpp
  bezier_patch.cpp
  obj_loader.cpp
)
shadecheck_include_root(TARGET scenes COMPONENT scenes)
target_link_libraries(scenes PUBLIC glm::glm PRIVATE tinyobjloader::tinyobjloader)
