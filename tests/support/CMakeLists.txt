# helpers shared by tests: running a child process, reading its files, closed forms, probes
add_library(bondsim_test_support STATIC run_process.cpp test_files.cpp probes_json.cpp csv_table.cpp)
target_include_directories(bondsim_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
bondsim_target_defaults(bondsim_test_support)
