# The command line as a user meets it: exit codes and --help, --version, signals, stale and
# refused outputs, names that would leave --out, NAME/VARIANT, and --jobs giving the same results
# as one job (cli_test.sh). Label cli.
if(TARGET orbitank_cli)
  add_test(NAME cli
    COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/cli_test.sh" $<TARGET_FILE:orbitank_cli>
            "${PROJECT_VERSION}")
  set_tests_properties(cli PROPERTIES LABELS cli TIMEOUT 900)
endif()
