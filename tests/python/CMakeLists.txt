# The Python module's tests (pytest, Debian's python3-pytest), one ctest per test_*.py file,
# label `python`. They import the build tree (build/python) and compare with C++ helpers and the
# CLI built here. Without pytest each test reports itself skipped (exit code 77).
add_executable(orbitank_reference_dynamics reference_dynamics.cpp)
target_link_libraries(orbitank_reference_dynamics PRIVATE orbitank::orbitank)
orbitank_set_warnings(orbitank_reference_dynamics)

set(env
  "PYTHONPATH=${ORBITANK_PY_BUILD_DIR}"
  "ORBITANK_SOURCE_DIR=${PROJECT_SOURCE_DIR}"
  "ORBITANK_REFERENCE_DYNAMICS=$<TARGET_FILE:orbitank_reference_dynamics>"
  "MPLBACKEND=Agg")
if(TARGET orbitank_cli)
  list(APPEND env "ORBITANK_CLI=$<TARGET_FILE:orbitank_cli>")
endif()
file(GLOB tests CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/test_*.py")
foreach(t ${tests})
  get_filename_component(name "${t}" NAME_WE)
  add_test(NAME python_${name}
           COMMAND ${Python3_EXECUTABLE} "${CMAKE_CURRENT_SOURCE_DIR}/run_pytest.py" "${t}"
           WORKING_DIRECTORY "${PROJECT_BINARY_DIR}")
  set_tests_properties(python_${name} PROPERTIES LABELS python ENVIRONMENT "${env}"
                       SKIP_RETURN_CODE 77 TIMEOUT 900)
endforeach()
