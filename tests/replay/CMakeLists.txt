# Replay pages: the data and page writer (gtest), and the pages in headless Chromium
# (replay_pages): skipped (exit 77) without node, chromium, web/node_modules or the bundle;
# scripts/test.sh installs them, so CI runs it. Both carry the label replay.
add_executable(orbitank_replay_tests replay_data_test.cpp)
target_link_libraries(orbitank_replay_tests PRIVATE orbitank_report GTest::gtest_main)
orbitank_set_warnings(orbitank_replay_tests)
gtest_discover_tests(orbitank_replay_tests PROPERTIES LABELS replay DISCOVERY_TIMEOUT 60)

if(TARGET orbitank_cli)
  add_test(NAME replay_pages
    COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/run_replay_test.sh" $<TARGET_FILE:orbitank_cli>
            "${PROJECT_SOURCE_DIR}" "${PROJECT_BINARY_DIR}/web" "${ORBITANK_HAVE_WEB}")
  set_tests_properties(replay_pages PROPERTIES LABELS replay SKIP_RETURN_CODE 77 TIMEOUT 900)
endif()
