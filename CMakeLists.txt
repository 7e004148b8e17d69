# bondsim: a bond-graph modeller (bondsim) and a 3D scene viewer (bondsim3d)
cmake_minimum_required(VERSION 3.25)
# C is enabled on purpose: VTK's config looks for MPI C and fails without it
project(bondsim VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)

option(BONDSIM_WERROR "Treat compiler warnings in our own code as errors" OFF)
option(BONDSIM_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(BONDSIM_FUZZ "Build the fuzz targets of tests/fuzz with libFuzzer (clang; the fuzz preset)" OFF)
option(BONDSIM_BUILD_TESTS "Build the test suite" ON)
option(BONDSIM_BUILD_BENCHMARKS "Build the benchmarks" ON)

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(BondsimWarnings)
include(BondsimDependencies)

add_subdirectory(libs)
add_subdirectory(apps)

if(BONDSIM_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(BONDSIM_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()

# model-side tools (e.g. the generator of the Robotino's STL parts)
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/models/CMakeLists.txt)
  add_subdirectory(models)
endif()

# cmake --install and cpack -G DEB
include(BondsimInstall)
include(BondsimPackage)
