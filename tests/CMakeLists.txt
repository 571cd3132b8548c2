# One test executable per module folder: tests/<module>/*_test.cpp -> orbitank_<module>_tests.
# tests/testing/ holds shared helpers (compare, malloc guard, random models).
include(GoogleTest)
file(GLOB ORBITANK_TEST_HELPERS CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/testing/*.cpp")
add_library(orbitank_testing STATIC ${ORBITANK_TEST_HELPERS})
target_link_libraries(orbitank_testing PUBLIC orbitank::orbitank GTest::gtest)
target_include_directories(orbitank_testing PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_compile_definitions(orbitank_testing PUBLIC
  ORBITANK_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
if(TARGET orbitank_mujoco)
  target_link_libraries(orbitank_testing PUBLIC orbitank_mujoco)
  target_compile_definitions(orbitank_testing PUBLIC ORBITANK_HAVE_MUJOCO=1)
endif()
orbitank_set_warnings(orbitank_testing)

foreach(module common dynamics robot plant control scenario report campaign)
  file(GLOB srcs CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/${module}/*_test.cpp")
  if(srcs)
    add_executable(orbitank_${module}_tests ${srcs})
    target_link_libraries(orbitank_${module}_tests PRIVATE orbitank_testing GTest::gtest_main)
    orbitank_set_warnings(orbitank_${module}_tests)
    gtest_discover_tests(orbitank_${module}_tests
      WORKING_DIRECTORY "${PROJECT_SOURCE_DIR}"
      PROPERTIES LABELS ${module}
      DISCOVERY_TIMEOUT 60)
  endif()
endforeach()

target_link_libraries(orbitank_report_tests PRIVATE orbitank_report)
target_link_libraries(orbitank_campaign_tests PRIVATE orbitank_campaign)

# The campaign command killed and resumed, and (with MPI) under mpirun -np 2, against --jobs 1.
if(TARGET orbitank_cli)
  set(campaign_cli_mpi "")
  if(MPI_CXX_FOUND)
    set(campaign_cli_mpi mpi)
  endif()
  add_test(NAME campaign_cli
    COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/campaign/campaign_cli_test.sh" $<TARGET_FILE:orbitank_cli>
            "${CMAKE_CURRENT_SOURCE_DIR}/data/campaign/small.yaml"
            "${PROJECT_BINARY_DIR}/campaign_cli_test" ${campaign_cli_mpi})
  set_tests_properties(campaign_cli PROPERTIES LABELS campaign TIMEOUT 600)
endif()

add_subdirectory(replay)
add_subdirectory(cli)
if(ORBITANK_HAVE_PYTHON)
  add_subdirectory(python)
else()  # visible in ctest's summary as skipped
  add_test(NAME python_bindings COMMAND ${CMAKE_COMMAND} -E echo "pybind11 or python3-dev missing")
  set_tests_properties(python_bindings PROPERTIES LABELS python SKIP_REGULAR_EXPRESSION "missing")
endif()

# The worked example of docs/adding_a_controller.md: compiled into the scenario tests, which
# register it (its one registration line) and run it from a scenario.
target_sources(orbitank_scenario_tests PRIVATE
  "${PROJECT_SOURCE_DIR}/examples/joint_pd/joint_pd_controller.cpp")
target_include_directories(orbitank_scenario_tests PRIVATE "${PROJECT_SOURCE_DIR}/examples/joint_pd")

# The install tree is usable from another CMake project: install into a scratch prefix,
# then configure and build examples/consumer against it.
add_test(NAME install_and_consume
  COMMAND ${CMAKE_COMMAND}
    -DBUILD_DIR=${PROJECT_BINARY_DIR}
    -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
    -DWORK_DIR=${PROJECT_BINARY_DIR}/consumer_check
    "-DPYTHON=$<$<BOOL:${ORBITANK_HAVE_PYTHON}>:${Python3_EXECUTABLE}>"
    "-DPYTHON_DIR=$<$<BOOL:${ORBITANK_HAVE_PYTHON}>:${ORBITANK_PYTHON_INSTALL_DIR}>"
    -P ${PROJECT_SOURCE_DIR}/cmake/OrbitankConsumerCheck.cmake)
set_tests_properties(install_and_consume PROPERTIES LABELS install TIMEOUT 600)

# The size rules (no src/ file over 500 lines, no function over 80): scripts/check_code_size.py
# over src/ (scripts/code_size_allowed.txt lists the functions still to be split), and on two
# fixtures so that the check itself is tested (81 lines fail, 80 pass).
find_package(Python3 COMPONENTS Interpreter QUIET)
if(Python3_Interpreter_FOUND)
  set(code_size "${PROJECT_SOURCE_DIR}/scripts/check_code_size.py")
  add_test(NAME code_size_src COMMAND ${Python3_EXECUTABLE} ${code_size}
           --allow "${PROJECT_SOURCE_DIR}/scripts/code_size_allowed.txt"
           "${PROJECT_SOURCE_DIR}/src")
  add_test(NAME code_size_fails_on_81_lines COMMAND ${Python3_EXECUTABLE} ${code_size}
           "${CMAKE_CURRENT_SOURCE_DIR}/data/code_size/long_function.cpp")
  add_test(NAME code_size_passes_80_lines COMMAND ${Python3_EXECUTABLE} ${code_size}
           "${CMAKE_CURRENT_SOURCE_DIR}/data/code_size/limit_function.cpp")
  set_tests_properties(code_size_fails_on_81_lines PROPERTIES
                       PASS_REGULAR_EXPRESSION "long_function.cpp:4: function TooLong has 81 lines")
  set_tests_properties(code_size_src code_size_fails_on_81_lines code_size_passes_80_lines
                       PROPERTIES LABELS style)
endif()
