# `cmake --install` installs the libraries, their public headers and a package
# config, so that another project can find_package(soarsim) and link soarsim::sim.
include(CMakePackageConfigHelpers)
include(GNUInstallDirs)

get_property(soarsim_targets GLOBAL PROPERTY SOARSIM_INSTALLED_TARGETS)
install(TARGETS ${soarsim_targets} soarsim_options
  EXPORT soarsimTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  INCLUDES DESTINATION include)
set_target_properties(soarsim_options PROPERTIES EXPORT_NAME options)
install(EXPORT soarsimTargets NAMESPACE soarsim::
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/soarsim)
configure_package_config_file(cmake/soarsimConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/soarsimConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/soarsim)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/soarsimConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES
  ${CMAKE_CURRENT_BINARY_DIR}/soarsimConfig.cmake
  ${CMAKE_CURRENT_BINARY_DIR}/soarsimConfigVersion.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/soarsim)
install(TARGETS soarsim RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
