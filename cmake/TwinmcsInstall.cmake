# SPDX-License-Identifier: BSD-3-Clause
# Install rules and the exported package config for find_package(twinmcs).
include(CMakePackageConfigHelpers)
install(TARGETS twinmcs twinmcs-cli EXPORT twinmcsTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY include/twinmcs state_spaces/include/twinmcs DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
set(TWINMCS_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/twinmcs)
install(EXPORT twinmcsTargets NAMESPACE twinmcs:: DESTINATION ${TWINMCS_CMAKE_DIR})
configure_package_config_file(cmake/twinmcsConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/twinmcsConfig.cmake INSTALL_DESTINATION ${TWINMCS_CMAKE_DIR})
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/twinmcsConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/twinmcsConfig.cmake
  ${CMAKE_CURRENT_BINARY_DIR}/twinmcsConfigVersion.cmake
  cmake/TwinmcsOmplTarget.cmake DESTINATION ${TWINMCS_CMAKE_DIR})
install(DIRECTORY scenarios/ DESTINATION ${CMAKE_INSTALL_DATADIR}/twinmcs/scenarios)
