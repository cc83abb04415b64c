# A renderer project outside shadecheck's tree that gates its own images with the
# installed compare library (tests/CMakeLists.txt, InstalledPackage): the five lines
# of the README's "Use compare from your project" section, and a program.
cmake_minimum_required(VERSION 3.25)
project(shadecheck_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
find_package(shadecheck 0.1 CONFIG REQUIRED)
add_executable(gate_two_renders gate_two_renders.cpp)
target_link_libraries(gate_two_renders PRIVATE shadecheck::compare)
