# Install rules and the exported CMake package: find_package(saferpath) gives saferpath::core
# and saferpath_add_plugin().
include(CMakePackageConfigHelpers)

set(SAFERPATH_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/saferpath)

install(TARGETS saferpath_core saferpath_sim saferpath_experiment EXPORT saferpathTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY framework/include/saferpath DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}
  FILES_MATCHING PATTERN "*.h")
install(FILES ${PROJECT_BINARY_DIR}/generated/include/saferpath/version.h
  DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/saferpath)
install(FILES framework/plugin_support/plugin_manifest.cpp
  DESTINATION ${CMAKE_INSTALL_DATADIR}/saferpath)
install(DIRECTORY configs/ DESTINATION ${CMAKE_INSTALL_DATADIR}/saferpath/configs)

install(EXPORT saferpathTargets NAMESPACE saferpath:: DESTINATION ${SAFERPATH_CMAKE_DIR})
configure_package_config_file(cmake/saferpathConfig.cmake.in
  ${PROJECT_BINARY_DIR}/saferpathConfig.cmake
  INSTALL_DESTINATION ${SAFERPATH_CMAKE_DIR}
  PATH_VARS CMAKE_INSTALL_DATADIR CMAKE_INSTALL_LIBDIR)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/saferpathConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMajorVersion)
install(FILES
  ${PROJECT_BINARY_DIR}/saferpathConfig.cmake
  ${PROJECT_BINARY_DIR}/saferpathConfigVersion.cmake
  cmake/SaferpathPlugin.cmake
  DESTINATION ${SAFERPATH_CMAKE_DIR})
