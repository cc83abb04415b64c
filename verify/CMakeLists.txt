# The pipelines (DESIGN.md): a case = scene x mode, its references, comparisons and
# gates; the sweep, highlight law, light orbit, mutation matrix and report assembly that
# build on it. The `shadecheck` command wires options to these calls.
add_library(verify STATIC
  gates.cpp
  memory_budget.cpp
  scene_reading.cpp
  verifier.cpp
  shader_check.cpp
  verify_run.cpp
  mutation_matrix.cpp
  sweep.cpp
  highlight_law.cpp
  light_orbit.cpp
  report_page.cpp
  provenance.cpp
)
shadecheck_include_root(TARGET verify COMPONENT verify)
target_link_libraries(verify PUBLIC compare report raster scenes image nlohmann_json::nlohmann_json
                             PRIVATE raytrace shading)
