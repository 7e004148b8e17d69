# fuzz targets (LLVMFuzzerTestOneInput) of the readers and decoders. Under BONDSIM_FUZZ (the
# `fuzz` preset, clang) each links libFuzzer; otherwise each links the standalone driver, which
# runs it once over its corpus. Either way ctest runs every target over the seed corpus that
# scripts/fuzz-corpus.sh assembles: a regression test (label unit). scripts/fuzz.sh fuzzes.
add_library(bondsim_fuzz_check STATIC fuzz_check.cpp)
target_include_directories(bondsim_fuzz_check PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
bondsim_target_defaults(bondsim_fuzz_check)
if(NOT BONDSIM_FUZZ)
  add_library(bondsim_fuzz_driver STATIC standalone_main.cpp)
  target_link_libraries(bondsim_fuzz_driver PUBLIC bondsim_fuzz_check)
  bondsim_target_defaults(bondsim_fuzz_driver)
endif()

add_executable(fuzz_ipc_seeds ipc_seeds.cpp)
target_link_libraries(fuzz_ipc_seeds PRIVATE bondsim::ipc)
bondsim_target_defaults(fuzz_ipc_seeds)

set(corpus ${CMAKE_CURRENT_BINARY_DIR}/corpus)
add_test(NAME fuzz_corpus
         COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/fuzz-corpus.sh ${corpus}
                 $<TARGET_FILE:fuzz_ipc_seeds>)
set_tests_properties(fuzz_corpus PROPERTIES LABELS "unit;fuzz" FIXTURES_SETUP fuzz_corpus)

# bondsim_add_fuzz_target(<name> LIBS ...): fuzz_<name> from <name>_fuzz.cpp, and the ctest
# test fuzz_<name> that runs it over corpus/<name>
function(bondsim_add_fuzz_target name)
  cmake_parse_arguments(ARG "" "" "LIBS" ${ARGN})
  add_executable(fuzz_${name} ${name}_fuzz.cpp)
  target_link_libraries(fuzz_${name} PRIVATE ${ARG_LIBS} bondsim_fuzz_check)
  bondsim_target_defaults(fuzz_${name})
  if(BONDSIM_FUZZ)
    target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  else()
    target_link_libraries(fuzz_${name} PRIVATE bondsim_fuzz_driver)
  endif()
  # -runs=0: libFuzzer runs every input once and stops; the standalone driver ignores it
  add_test(NAME fuzz_${name} COMMAND fuzz_${name} -runs=0 ${corpus}/${name})
  set_tests_properties(fuzz_${name} PROPERTIES LABELS "unit;fuzz" FIXTURES_REQUIRED fuzz_corpus
                                               TIMEOUT 600)
endfunction()

bondsim_add_fuzz_target(bondgraph_reader LIBS bondsim::bondgraph)
bondsim_add_fuzz_target(expr_parser LIBS bondsim::expr)
bondsim_add_fuzz_target(scene_reader LIBS bondsim::scene)
bondsim_add_fuzz_target(stl_reader LIBS bondsim::scene)
bondsim_add_fuzz_target(ipc_decoder LIBS bondsim::ipc)
