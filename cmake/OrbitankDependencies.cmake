# Every external dependency, all from Debian packages (see README). No downloads.
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(urdfdom REQUIRED)
find_package(Threads REQUIRED)

if(ORBITANK_BUILD_APPS)
  find_package(CLI11 REQUIRED)
endif()
if(ORBITANK_BUILD_TESTS)
  find_package(GTest REQUIRED)
endif()
if(ORBITANK_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
endif()

# Debian 12's mujocoConfig.cmake names a missing qhull include folder, so locate the
# library and header directly.
if(ORBITANK_WITH_MUJOCO AND (ORBITANK_BUILD_TESTS OR ORBITANK_BUILD_BENCHMARKS))
  find_library(MUJOCO_LIBRARY NAMES mujoco)
  find_path(MUJOCO_INCLUDE_DIR NAMES mujoco/mujoco.h)
  if(NOT MUJOCO_LIBRARY OR NOT MUJOCO_INCLUDE_DIR)
    message(FATAL_ERROR "MuJoCo not found: install libmujoco-dev, or configure with -DORBITANK_WITH_MUJOCO=OFF")
  endif()
  add_library(orbitank_mujoco INTERFACE)
  target_link_libraries(orbitank_mujoco INTERFACE ${MUJOCO_LIBRARY})
  target_include_directories(orbitank_mujoco SYSTEM INTERFACE ${MUJOCO_INCLUDE_DIR})
endif()

# Python bindings (python/): Debian's python3-dev and pybind11-dev. Off, with a note, when either
# is missing. Debian's /usr/bin/python3 is preferred over an earlier python3 in PATH (pyenv, a
# venv), because python3-numpy and python3-pytest belong to it; -DPython3_EXECUTABLE overrides.
set(ORBITANK_HAVE_PYTHON OFF)
if(ORBITANK_PYTHON)
  if(NOT Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
    set(Python3_EXECUTABLE /usr/bin/python3)
  endif()
  find_package(Python3 COMPONENTS Interpreter Development.Module)
  if(Python3_FOUND)
    find_package(pybind11 CONFIG QUIET)
  endif()
  if(Python3_FOUND AND pybind11_FOUND)
    set(ORBITANK_HAVE_PYTHON ON)
    message(STATUS "Python bindings: pybind11 ${pybind11_VERSION}, ${Python3_EXECUTABLE}")
  else()
    message(STATUS "Python bindings off: needs python3-dev and pybind11-dev")
  endif()
endif()
