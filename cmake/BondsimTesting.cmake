# helpers for the test tree

# bondsim_test_timeout(<var> <seconds>): a ctest TIMEOUT, which only guards against a hang. Under
# BONDSIM_SANITIZE it is four times as long: ASan and UBSan make the apps 2 to 5 times slower, and
# the suite also runs beside other builds on a loaded machine
function(bondsim_test_timeout var seconds)
  if(BONDSIM_SANITIZE)
    math(EXPR seconds "${seconds} * 4")
  endif()
  set(${var} ${seconds} PARENT_SCOPE)
endfunction()

# bondsim_add_gtest(<name> SOURCES ... LIBS ... LABELS ... [FIXTURES_REQUIRED f]): a
# GoogleTest executable whose tests are discovered one by one and carry the given ctest
# labels (and need the ctest fixture f)
function(bondsim_add_gtest name)
  cmake_parse_arguments(ARG "" "FIXTURES_REQUIRED" "SOURCES;LIBS;LABELS;ENVIRONMENT" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE
    BONDSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    BONDSIM_BINARY_DIR="${PROJECT_BINARY_DIR}")
  bondsim_target_defaults(${name})
  set(props LABELS "${ARG_LABELS}")
  if(ARG_ENVIRONMENT)
    list(APPEND props ENVIRONMENT "${ARG_ENVIRONMENT}")
  endif()
  if(ARG_FIXTURES_REQUIRED)
    list(APPEND props FIXTURES_REQUIRED ${ARG_FIXTURES_REQUIRED})
  endif()
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES ${props})
endfunction()

# bondsim_add_display_test(<name> COMMAND ... LABELS ...): a test that needs an X
# display; it runs on $DISPLAY when set, else under its own xvfb-run
function(bondsim_add_display_test name)
  cmake_parse_arguments(ARG "" "WORKING_DIRECTORY" "COMMAND;LABELS" ${ARGN})
  add_test(NAME ${name}
    COMMAND ${PROJECT_SOURCE_DIR}/cmake/run-with-display.sh ${ARG_COMMAND})
  bondsim_test_timeout(timeout 300)
  set_tests_properties(${name} PROPERTIES LABELS "${ARG_LABELS}" TIMEOUT ${timeout})
  if(ARG_WORKING_DIRECTORY)
    set_tests_properties(${name} PROPERTIES WORKING_DIRECTORY ${ARG_WORKING_DIRECTORY})
  endif()
endfunction()

# bondsim_add_gui_gtest(<name> SOURCES ... LIBS ... LABELS ...): a GoogleTest
# executable that needs a display; registered as one ctest test under a display
function(bondsim_add_gui_gtest name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS;LABELS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE
    BONDSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    BONDSIM_BINARY_DIR="${PROJECT_BINARY_DIR}")
  bondsim_target_defaults(${name})
  bondsim_add_display_test(${name} COMMAND $<TARGET_FILE:${name}> LABELS ${ARG_LABELS})
  # a GTEST_SKIP inside shows as a skipped ctest test, which scripts/test.sh counts
  set_tests_properties(${name} PROPERTIES SKIP_REGULAR_EXPRESSION "\\[  SKIPPED \\]")
endfunction()

# bondsim_add_qtest(<name> SOURCES ... LIBS ... LABELS ... [TIMEOUT seconds]): a QTest
# executable (QTEST_MAIN) that needs a display, run as one ctest test; TIMEOUT (default 300, a
# guard against hangs only) is its ctest TIMEOUT and QTest's watchdog for each test function
function(bondsim_add_qtest name)
  cmake_parse_arguments(ARG "" "TIMEOUT" "SOURCES;LIBS;LABELS" ${ARGN})
  if(NOT ARG_TIMEOUT)
    set(ARG_TIMEOUT 300)
  endif()
  add_executable(${name} ${ARG_SOURCES})
  set_target_properties(${name} PROPERTIES AUTOMOC ON)
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} Qt6::Test)
  target_compile_definitions(${name} PRIVATE
    BONDSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    BONDSIM_BINARY_DIR="${PROJECT_BINARY_DIR}")
  bondsim_target_defaults(${name})
  bondsim_add_display_test(${name} COMMAND $<TARGET_FILE:${name}> LABELS ${ARG_LABELS})
  # QTest's own watchdog (300 s by default) would abort a slow run before the ctest TIMEOUT
  bondsim_test_timeout(timeout ${ARG_TIMEOUT})
  math(EXPR watchdog "${timeout} * 1000")
  set_tests_properties(${name} PROPERTIES TIMEOUT ${timeout}
    ENVIRONMENT "QTEST_FUNCTION_TIMEOUT=${watchdog}")
endfunction()
