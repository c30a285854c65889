include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

# The public headers, by directory (headers internal to a layer live in src/<layer>/).
install(DIRECTORY ${PROJECT_SOURCE_DIR}/include/bimanip DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}
  FILES_MATCHING PATTERN "*.hpp")
# The default cell and planner configs, found there by an installed library (common/config_file).
install(DIRECTORY ${PROJECT_SOURCE_DIR}/config/ DESTINATION ${CMAKE_INSTALL_DATADIR}/bimanip/config)
install(EXPORT bimanipTargets NAMESPACE bimanip:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/bimanip)
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/bimanipConfig.cmake.in
  ${CMAKE_BINARY_DIR}/bimanipConfig.cmake INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/bimanip)
write_basic_package_version_file(${CMAKE_BINARY_DIR}/bimanipConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_BINARY_DIR}/bimanipConfig.cmake ${CMAKE_BINARY_DIR}/bimanipConfigVersion.cmake
  ${PROJECT_SOURCE_DIR}/cmake/BimanipOmpl.cmake DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/bimanip)
