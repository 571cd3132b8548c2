add_executable(orbitank_cli orbitank/main.cpp orbitank/campaign_command.cpp
  orbitank/run_command.cpp orbitank/interrupt.cpp)
set_target_properties(orbitank_cli PROPERTIES OUTPUT_NAME orbitank)
target_link_libraries(orbitank_cli PRIVATE orbitank::orbitank orbitank::orbitank_report orbitank::orbitank_campaign CLI11::CLI11)
orbitank_set_warnings(orbitank_cli)
install(TARGETS orbitank_cli RUNTIME DESTINATION bin)
