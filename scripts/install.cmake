# `cmake --install`: the libraries that gate any renderer's images (DESIGN.md) -- image,
# compare and report -- with their headers and an exported package, so that another
# project uses them as find_package(shadecheck) and links shadecheck::compare.
include(CMakePackageConfigHelpers)
set(SHADECHECK_INSTALL_CMAKEDIR lib/cmake/shadecheck)
install(TARGETS image compare report EXPORT shadecheckTargets ARCHIVE DESTINATION lib)
foreach(component image compare report)
  install(DIRECTORY ${PROJECT_SOURCE_DIR}/${component}/ DESTINATION include/shadecheck/${component}
          FILES_MATCHING PATTERN "*.h")
endforeach()
install(EXPORT shadecheckTargets NAMESPACE shadecheck:: DESTINATION ${SHADECHECK_INSTALL_CMAKEDIR})
configure_package_config_file(${PROJECT_SOURCE_DIR}/scripts/shadecheckConfig.cmake.in
  ${PROJECT_BINARY_DIR}/shadecheckConfig.cmake INSTALL_DESTINATION ${SHADECHECK_INSTALL_CMAKEDIR})
write_basic_package_version_file(${PROJECT_BINARY_DIR}/shadecheckConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/shadecheckConfig.cmake ${PROJECT_BINARY_DIR}/shadecheckConfigVersion.cmake
        DESTINATION ${SHADECHECK_INSTALL_CMAKEDIR})
