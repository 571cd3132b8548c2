# Install rules and the exported targets orbitank::orbitank (core) and orbitank::orbitank_report
# (plots and report) and orbitank::orbitank_campaign (campaigns) for find_package(orbitank).
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

install(TARGETS orbitank orbitank_report orbitank_campaign EXPORT orbitankTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY include/orbitank DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY models scenarios campaigns DESTINATION ${CMAKE_INSTALL_DATADIR}/orbitank)
install(FILES LICENSE README.md CHANGELOG.md DESTINATION ${CMAKE_INSTALL_DOCDIR})
install(EXPORT orbitankTargets NAMESPACE orbitank:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/orbitank)
set(ORBITANK_CONFIG_WITH_MPI ${MPI_CXX_FOUND})
configure_package_config_file(cmake/orbitankConfig.cmake.in
  "${PROJECT_BINARY_DIR}/orbitankConfig.cmake"
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/orbitank)
write_basic_package_version_file("${PROJECT_BINARY_DIR}/orbitankConfigVersion.cmake"
  COMPATIBILITY SameMinorVersion)
install(FILES "${PROJECT_BINARY_DIR}/orbitankConfig.cmake" "${PROJECT_BINARY_DIR}/orbitankConfigVersion.cmake"
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/orbitank)
