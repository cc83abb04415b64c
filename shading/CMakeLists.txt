# The shading formulas: one file, legal GLSL 3.30 and C++ with GLM (see blinn_phong.glsl).
add_library(shading INTERFACE)
shadecheck_include_root(TARGET shading COMPONENT shading INTERFACE)
target_link_libraries(shading INTERFACE glm::glm)
