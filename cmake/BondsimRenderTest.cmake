# Render baselines: bondsim_add_render_test(<name> ARGS <bondsim3d arguments...>
#                                          [CHANNEL_TOLERANCE n] [MAX_FRACTION f])
#
# The test runs the viewer itself headless (bondsim3d ARGS --screenshot <actual>) under a
# display, then compare_images checks <actual> against tests/baselines/<name>.png: a pixel
# differs when one of its channels is off by more than CHANNEL_TOLERANCE (0-255, default 10),
# and the test fails when more than MAX_FRACTION (0-1, default 0.005) of the pixels differ.
# The actual image and a diff image stay in <build>/render-tests/ and their paths are printed.
#
# Regenerate the baselines with the app itself:
#   BONDSIM_UPDATE_BASELINES=1 ctest --test-dir build/dev -L render_baseline
#
# This file is also the test's runner: `cmake -P BondsimRenderTest.cmake` with -D variables.

if(CMAKE_SCRIPT_MODE_FILE)
  # runner: APP COMPARE BASELINE ACTUAL DIFF ARGS (joined with '|') TOLERANCE FRACTION
  string(REPLACE "|" ";" args "${ARGS}")
  file(REMOVE "${ACTUAL}" "${DIFF}")
  get_filename_component(folder "${ACTUAL}" DIRECTORY)
  file(MAKE_DIRECTORY "${folder}")
  execute_process(COMMAND "${APP}" ${args} --screenshot "${ACTUAL}" RESULT_VARIABLE rc
                  OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "bondsim3d failed (exit ${rc}):\n${out}${err}")
  endif()
  if("$ENV{BONDSIM_UPDATE_BASELINES}" STREQUAL "1")
    file(COPY_FILE "${ACTUAL}" "${BASELINE}")
    message(STATUS "baseline updated: ${BASELINE}")
    return()
  endif()
  if(NOT EXISTS "${BASELINE}")
    message(FATAL_ERROR "no baseline ${BASELINE}\n  actual: ${ACTUAL}\n"
                        "  create it with BONDSIM_UPDATE_BASELINES=1 ctest -L render_baseline")
  endif()
  execute_process(COMMAND "${COMPARE}" "${BASELINE}" "${ACTUAL}" "${DIFF}"
                          --channel-tolerance ${TOLERANCE} --max-fraction ${FRACTION}
                  RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "render test failed: the image differs from its baseline (see above)")
  endif()
  return()
endif()

function(bondsim_add_render_test name)
  cmake_parse_arguments(ARG "" "CHANNEL_TOLERANCE;MAX_FRACTION" "ARGS" ${ARGN})
  if(NOT DEFINED ARG_CHANNEL_TOLERANCE)
    set(ARG_CHANNEL_TOLERANCE 10)
  endif()
  if(NOT DEFINED ARG_MAX_FRACTION)
    set(ARG_MAX_FRACTION 0.005)
  endif()
  string(REPLACE ";" "|" joined "${ARG_ARGS}")
  set(out ${PROJECT_BINARY_DIR}/render-tests)
  add_test(NAME render_baseline_${name}
    COMMAND ${PROJECT_SOURCE_DIR}/cmake/run-with-display.sh ${CMAKE_COMMAND}
      -DAPP=$<TARGET_FILE:bondsim3d> -DCOMPARE=$<TARGET_FILE:compare_images>
      -DBASELINE=${PROJECT_SOURCE_DIR}/tests/baselines/${name}.png
      -DACTUAL=${out}/${name}.png -DDIFF=${out}/${name}_diff.png
      -DARGS=${joined} -DTOLERANCE=${ARG_CHANNEL_TOLERANCE} -DFRACTION=${ARG_MAX_FRACTION}
      -P ${CMAKE_CURRENT_FUNCTION_LIST_FILE})
  bondsim_test_timeout(timeout 300)
  set_tests_properties(render_baseline_${name} PROPERTIES LABELS "render;render_baseline"
                                                          TIMEOUT ${timeout})
endfunction()
