# The `shadecheck` command: argument parsing and wiring only.
configure_file(version.h.in ${CMAKE_CURRENT_BINARY_DIR}/generated/cli/version.h @ONLY)
add_executable(shadecheck
  main.cpp
  info_command.cpp
  scene_options.cpp
  effects_option.cpp
  render_command.cpp
  compare_command.cpp
  verify_command.cpp
  shader_option.cpp
  mutate_command.cpp
  progress_bar.cpp
  sweep_command.cpp
  report_command.cpp
)
shadecheck_include_root(TARGET shadecheck COMPONENT cli)
target_include_directories(shadecheck PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(shadecheck PRIVATE verify raster raytrace report compare scenes image CLI11::CLI11 nlohmann_json::nlohmann_json)
