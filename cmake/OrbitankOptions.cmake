# One place for language level and warnings.
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

# Applied to every orbitank target through orbitank_set_warnings().
function(orbitank_set_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow=local
                                           -Wnon-virtual-dtor -Wno-unknown-pragmas)
endfunction()

# Release builds: -O3 (Eigen benefits) without -march=native so binaries stay portable;
# ORBITANK_NATIVE=ON adds -march=native for benchmark machines.
option(ORBITANK_NATIVE "Compile with -march=native" OFF)
if(CMAKE_BUILD_TYPE STREQUAL "Release")
  set(CMAKE_CXX_FLAGS_RELEASE "-O3 -DNDEBUG")
endif()
