# The orbitank core library: one target, sources grouped by module folder (common, model,
# dynamics, robot, plant, control, scenario, log). New .cpp files are picked up automatically.
# report/ is its own library (orbitank_report: gnuplot, HTML), and so is campaign/
# (orbitank_campaign: Monte Carlo, sweeps, MPI), both built below.
file(GLOB_RECURSE ORBITANK_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp")
list(FILTER ORBITANK_SOURCES EXCLUDE REGEX "/src/(report|campaign)/")

# Built-in robot (models/) embedded in the binary so nothing needs a path at run time.
set(ORBITANK_EMBED_DIR "${CMAKE_CURRENT_BINARY_DIR}/embedded")
file(GLOB ORBITANK_MODEL_FILES CONFIGURE_DEPENDS "${PROJECT_SOURCE_DIR}/models/*.urdf"
     "${PROJECT_SOURCE_DIR}/models/*.yaml" "${PROJECT_SOURCE_DIR}/scenarios/*.yaml"
     "${PROJECT_SOURCE_DIR}/campaigns/*.yaml")
add_custom_command(
  OUTPUT "${ORBITANK_EMBED_DIR}/embedded_files.cpp"
  COMMAND ${CMAKE_COMMAND} -DOUT=${ORBITANK_EMBED_DIR}/embedded_files.cpp
          "-DFILES=${ORBITANK_MODEL_FILES}" -DROOT=${PROJECT_SOURCE_DIR}
          -P "${PROJECT_SOURCE_DIR}/cmake/OrbitankEmbed.cmake"
  DEPENDS ${ORBITANK_MODEL_FILES} "${PROJECT_SOURCE_DIR}/cmake/OrbitankEmbed.cmake"
  COMMENT "Embedding built-in models and scenarios"
  VERBATIM)

add_library(orbitank ${ORBITANK_SOURCES} "${ORBITANK_EMBED_DIR}/embedded_files.cpp")
add_library(orbitank::orbitank ALIAS orbitank)
target_include_directories(orbitank PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
                                           $<INSTALL_INTERFACE:include>)
target_link_libraries(orbitank PUBLIC Eigen3::Eigen
                               PRIVATE yaml-cpp urdfdom::urdfdom_model Threads::Threads)
orbitank_set_warnings(orbitank)
set_target_properties(orbitank PROPERTIES EXPORT_NAME orbitank)
# The one place the version is defined is project(... VERSION) in the top CMakeLists.txt.
set_source_files_properties(common/version.cpp PROPERTIES
  COMPILE_DEFINITIONS "ORBITANK_VERSION=\"${PROJECT_VERSION}\"")

add_subdirectory(campaign)
add_subdirectory(report)
