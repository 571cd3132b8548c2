# The Python module `orbitank` (docs/python.md): the pure-Python package python/orbitank/ (with
# its type stubs) and the pybind11 extension orbitank._orbitank built from python/src/. Both land
# in build/python/orbitank, so PYTHONPATH=build/python imports the build tree; `cmake --install`
# puts them under ORBITANK_PYTHON_INSTALL_DIR.
include(GNUInstallDirs)
file(GLOB ORBITANK_PY_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp")
pybind11_add_module(orbitank_python MODULE NO_EXTRAS ${ORBITANK_PY_SOURCES})
target_link_libraries(orbitank_python PRIVATE orbitank::orbitank orbitank::orbitank_campaign yaml-cpp)
# The dict -> parameter reader reuses the scenario module's YAML reader (src/scenario/).
target_include_directories(orbitank_python PRIVATE "${PROJECT_SOURCE_DIR}/src/scenario"
                                                   "${CMAKE_CURRENT_SOURCE_DIR}/src")
orbitank_set_warnings(orbitank_python)
set(ORBITANK_PY_BUILD_DIR "${PROJECT_BINARY_DIR}/python" CACHE INTERNAL "")
set_target_properties(orbitank_python PROPERTIES
  OUTPUT_NAME _orbitank
  CXX_VISIBILITY_PRESET hidden
  VISIBILITY_INLINES_HIDDEN ON
  LIBRARY_OUTPUT_DIRECTORY "${ORBITANK_PY_BUILD_DIR}/orbitank")

# The package's Python files next to the extension.
file(GLOB ORBITANK_PY_FILES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/orbitank/*.py"
     "${CMAKE_CURRENT_SOURCE_DIR}/orbitank/*.pyi" "${CMAKE_CURRENT_SOURCE_DIR}/orbitank/py.typed")
set(copied "")
foreach(f ${ORBITANK_PY_FILES})
  get_filename_component(name "${f}" NAME)
  set(out "${ORBITANK_PY_BUILD_DIR}/orbitank/${name}")
  add_custom_command(OUTPUT "${out}" COMMAND ${CMAKE_COMMAND} -E copy_if_different "${f}" "${out}"
                     DEPENDS "${f}" VERBATIM)
  list(APPEND copied "${out}")
endforeach()
add_custom_target(orbitank_python_files ALL DEPENDS ${copied})
add_dependencies(orbitank_python orbitank_python_files)

set(ORBITANK_PYTHON_INSTALL_DIR
    "${CMAKE_INSTALL_LIBDIR}/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/dist-packages"
    CACHE STRING "Where `cmake --install` puts the Python package (relative to the prefix)")
install(TARGETS orbitank_python LIBRARY DESTINATION "${ORBITANK_PYTHON_INSTALL_DIR}/orbitank")
install(FILES ${ORBITANK_PY_FILES} DESTINATION "${ORBITANK_PYTHON_INSTALL_DIR}/orbitank")
