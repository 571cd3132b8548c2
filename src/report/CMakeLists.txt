# orbitank_report: plots (gnuplot via std::system) and the Markdown / HTML report of a set of
# runs. Kept out of the core library, which runs no processes and writes no HTML.
file(GLOB ORBITANK_REPORT_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp")
add_library(orbitank_report ${ORBITANK_REPORT_SOURCES})
add_library(orbitank::orbitank_report ALIAS orbitank_report)
target_link_libraries(orbitank_report PUBLIC orbitank)
orbitank_set_warnings(orbitank_report)
set_target_properties(orbitank_report PROPERTIES EXPORT_NAME orbitank_report)
