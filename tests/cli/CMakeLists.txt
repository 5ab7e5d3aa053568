# Command-line tests: shell scripts run against the built proctex binary.

add_test(NAME cli.spectrum
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/spectrum_test.sh $<TARGET_FILE:proctex>)
set_tests_properties(cli.spectrum PROPERTIES LABELS quick)
