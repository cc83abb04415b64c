# The pipelines (DESIGN.md): a case = scene x mode, its references, comparisons and
# gates; the sweep, highlight law, light orbit, mutation matrix and report assembly that
# build on it. The `shadecheck` command wires options to these calls.
add_library(verify STATIC
  gates.cpp
  memory_budget.cpp
  scene_reading.cpp
  verifier.cpp
  shader_check.cpp
  shader_scenes.cpp
  shader_mutation.cpp
  verify_run.cpp
  mutation_matrix.cpp
  sweep.cpp
  highlight_law.cpp
  light_orbit.cpp
  report_page.cpp
  provenance.cpp
)
# The shader check's shipped scenes, built in (verify/shader_scenes.h): `verify --shader`
# without a scene needs no source tree.
shadecheck_embed_text(TARGET verify
  HEADER ${CMAKE_CURRENT_BINARY_DIR}/generated/verify/shipped_scenes.h
  NAMESPACE shadecheck::verify::shipped DELIMITER scene
  INCLUDE verify/shader_scenes.h SOURCE_STRUCT ShippedScene
  FILES emissionTwoLights=scenes/catalog/shader/emission-two-lights.scene
        manyLights=scenes/catalog/shader/many-lights.scene
        farFromOrigin=scenes/catalog/shader/far-from-origin.scene)
target_include_directories(verify PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
shadecheck_include_root(TARGET verify COMPONENT verify)
target_link_libraries(verify PUBLIC compare report raster scenes image nlohmann_json::nlohmann_json
                             PRIVATE raytrace shading)
