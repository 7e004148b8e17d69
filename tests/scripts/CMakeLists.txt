# the scripts under scripts/
add_test(NAME check_skips_test
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_skips_test.sh
          ${PROJECT_SOURCE_DIR}/scripts/check-skips.sh)
set_tests_properties(check_skips_test PROPERTIES LABELS unit)
