cmake_minimum_required(VERSION 3.22)
project(orbitank VERSION 0.1.0 LANGUAGES CXX)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(ORBITANK_BUILD_TESTS "Build the unit tests" ON)
option(ORBITANK_BUILD_BENCHMARKS "Build the Google Benchmark targets" ON)
option(ORBITANK_BUILD_APPS "Build the orbitank command-line tool" ON)
option(ORBITANK_WITH_MUJOCO "Build the MuJoCo cross-checks (tests and benchmarks)" ON)

list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")
include(OrbitankOptions)
include(OrbitankDependencies)

add_subdirectory(src)
add_subdirectory(web)
if(ORBITANK_BUILD_APPS)
  add_subdirectory(apps)
  if(TARGET orbitank_web)  # the CLI's reports copy the replay bundle: build it with the CLI
    add_dependencies(orbitank_cli orbitank_web)
  endif()
endif()
if(ORBITANK_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(ORBITANK_BUILD_BENCHMARKS)
  add_subdirectory(benchmarks)
endif()

include(OrbitankInstall)
