# orbitank_report: plots (gnuplot via std::system) and the Markdown / HTML report of a set of
# runs. Kept out of the core library, which runs no processes and writes no HTML.
file(GLOB ORBITANK_REPORT_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp")
add_library(orbitank_report ${ORBITANK_REPORT_SOURCES})
add_library(orbitank::orbitank_report ALIAS orbitank_report)
target_link_libraries(orbitank_report PUBLIC orbitank orbitank_campaign)
orbitank_set_warnings(orbitank_report)
set_target_properties(orbitank_report PROPERTIES EXPORT_NAME orbitank_report)

# The replay pages copy the page bundle (built by web/CMakeLists.txt) from here at run time.
set_source_files_properties(replay_page.cpp PROPERTIES COMPILE_DEFINITIONS
                            "ORBITANK_REPLAY_BUNDLE_DIR=\"${PROJECT_BINARY_DIR}/web\"")
