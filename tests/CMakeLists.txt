# tests mirror the source tree: tests/<lib>/<thing>_test.cpp, one ctest label per layer
find_package(GTest REQUIRED)
include(GoogleTest)
include(BondsimTesting)
include(BondsimRenderTest)

set(BONDSIM_SOURCE_DIR ${PROJECT_SOURCE_DIR})
add_subdirectory(support)
foreach(dir files expr bondgraph diagram dae scene ipc render ui apps models packaging scripts fuzz)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
