# The `shadecheck` command: argument parsing and wiring only.
add_executable(shadecheck
  main.cpp
  huge_pages.cpp
  info_command.cpp
  scene_options.cpp
  memory_option.cpp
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
target_link_libraries(shadecheck PRIVATE verify raster raytrace report compare scenes image CLI11::CLI11 nlohmann_json::nlohmann_json)
