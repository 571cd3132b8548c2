# The replay page's script bundle (three.js, urdf-loader, uPlot and web/src/), built with esbuild
# from the npm packages that scripts/install_deps.sh installs into web/node_modules. Without node
# or those packages the target is left out: the reports then say that the bundle is missing.
find_program(ORBITANK_NODE node)
set(ORBITANK_WEB_OUT "${PROJECT_BINARY_DIR}/web")
set(ORBITANK_WEB_MODULES "${CMAKE_CURRENT_SOURCE_DIR}/node_modules")
if(ORBITANK_NODE AND EXISTS "${ORBITANK_WEB_MODULES}/esbuild/package.json"
   AND EXISTS "${ORBITANK_WEB_MODULES}/three/package.json")
  file(GLOB ORBITANK_WEB_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/src/*")
  add_custom_command(
    OUTPUT "${ORBITANK_WEB_OUT}/orbitank_replay.js" "${ORBITANK_WEB_OUT}/orbitank_replay.css"
    COMMAND "${ORBITANK_NODE}" "${CMAKE_CURRENT_SOURCE_DIR}/build.mjs" "${ORBITANK_WEB_OUT}"
    DEPENDS ${ORBITANK_WEB_SOURCES} "${CMAKE_CURRENT_SOURCE_DIR}/build.mjs"
            "${CMAKE_CURRENT_SOURCE_DIR}/package-lock.json"
    WORKING_DIRECTORY "${CMAKE_CURRENT_SOURCE_DIR}"
    COMMENT "Bundling the replay page (esbuild)"
    VERBATIM)
  add_custom_target(orbitank_web ALL DEPENDS "${ORBITANK_WEB_OUT}/orbitank_replay.js")
  set(ORBITANK_HAVE_WEB ON CACHE INTERNAL "replay bundle target exists")
else()
  message(STATUS "orbitank: node or web/node_modules missing: replay page bundle not built "
                 "(bash scripts/install_deps.sh installs them)")
  set(ORBITANK_HAVE_WEB OFF CACHE INTERNAL "replay bundle target exists")
endif()
