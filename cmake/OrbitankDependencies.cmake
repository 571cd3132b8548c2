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
