# The shading formulas: one file, legal GLSL 3.30 and C++ with GLM (see blinn_phong.glsl).
add_library(shading INTERFACE)
target_include_directories(shading INTERFACE ${PROJECT_SOURCE_DIR})
target_link_libraries(shading INTERFACE glm::glm)
