# The fixture of the package tests: `cmake -DBUILD=<build folder> -DOUT=<scratch folder>
# -P build_package.cmake` makes the .deb with cpack into OUT and unpacks it with
# dpkg -x into OUT/root, where the tests find the installed files.
file(REMOVE_RECURSE "${OUT}")
file(MAKE_DIRECTORY "${OUT}")
execute_process(COMMAND cpack -G DEB --config "${BUILD}/CPackConfig.cmake" -B "${OUT}"
                WORKING_DIRECTORY "${BUILD}" RESULT_VARIABLE rc OUTPUT_VARIABLE out
                ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "cpack failed (exit ${rc}):\n${out}${err}")
endif()
file(GLOB debs "${OUT}/bondsim_*.deb")
list(LENGTH debs count)
if(NOT count EQUAL 1)
  message(FATAL_ERROR "cpack made ${count} .deb files in ${OUT}, not one:\n${out}")
endif()
file(RENAME "${debs}" "${OUT}/bondsim.deb")
execute_process(COMMAND dpkg-deb -x "${OUT}/bondsim.deb" "${OUT}/root" RESULT_VARIABLE rc
                ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "dpkg-deb -x failed (exit ${rc}): ${err}")
endif()
file(SIZE "${OUT}/bondsim.deb" size)
message(STATUS "package: ${OUT}/bondsim.deb (${size} bytes), unpacked into ${OUT}/root")
