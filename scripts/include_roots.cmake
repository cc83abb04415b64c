# One include root per component (DESIGN.md, "The house"): `#include "compare/gate.h"`
# resolves only for a target that links compare, because the folder a target sees is
# build/include-roots/compare, which holds nothing but a link named compare to the
# component's sources. So an include across a boundary that CMake does not allow fails to
# compile, instead of being caught by scripts/check-boundaries alone.
#
# shadecheck_include_root(TARGET target COMPONENT folder [INTERFACE])
# Installed headers live in include/shadecheck/<folder>/ (scripts/install.cmake).
function(shadecheck_include_root)
  cmake_parse_arguments(ROOT "INTERFACE" "TARGET;COMPONENT" "" ${ARGN})
  set(root "${PROJECT_BINARY_DIR}/include-roots/${ROOT_COMPONENT}")
  file(MAKE_DIRECTORY "${root}")
  if(NOT EXISTS "${root}/${ROOT_COMPONENT}")
    file(CREATE_LINK "${PROJECT_SOURCE_DIR}/${ROOT_COMPONENT}" "${root}/${ROOT_COMPONENT}" SYMBOLIC)
  endif()
  set(scope PUBLIC)
  if(ROOT_INTERFACE)
    set(scope INTERFACE)
  endif()
  target_include_directories(${ROOT_TARGET} ${scope}
    $<BUILD_INTERFACE:${root}>
    $<INSTALL_INTERFACE:include/shadecheck>)
endfunction()
