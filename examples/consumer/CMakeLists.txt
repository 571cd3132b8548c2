# A minimal downstream project: find_package(orbitank) and link orbitank::orbitank (the core)
# and orbitank::orbitank_report (plots and report).
cmake_minimum_required(VERSION 3.22)
project(orbitank_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
find_package(orbitank REQUIRED)
add_executable(orbitank_consumer main.cpp)
target_link_libraries(orbitank_consumer PRIVATE orbitank::orbitank orbitank::orbitank_report)
