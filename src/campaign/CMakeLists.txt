# orbitank_campaign: campaigns of runs (Monte Carlo, grids), their statistics, the resumable run
# log, shards and the MPI driver. MPI is optional: found, the driver is built in
# (ORBITANK_HAVE_MPI); absent, `mpirun` campaigns are refused with a message and all else works.
file(GLOB ORBITANK_CAMPAIGN_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp")
add_library(orbitank_campaign ${ORBITANK_CAMPAIGN_SOURCES})
add_library(orbitank::orbitank_campaign ALIAS orbitank_campaign)
target_link_libraries(orbitank_campaign PUBLIC orbitank
                                        PRIVATE yaml-cpp Threads::Threads)
if(MPI_CXX_FOUND)
  target_link_libraries(orbitank_campaign PRIVATE MPI::MPI_CXX)
  target_compile_definitions(orbitank_campaign PRIVATE ORBITANK_HAVE_MPI=1)
endif()
orbitank_set_warnings(orbitank_campaign)
set_target_properties(orbitank_campaign PROPERTIES EXPORT_NAME orbitank_campaign)
