# the Robotino model runs: wall time of the paper's run, sparse KLU against dense difference
# quotients; and the tool that draws the plots of docs/robotino.md
if(benchmark_FOUND)
  add_executable(robotino_bench robotino_bench.cpp model_file_run.cpp)
  target_link_libraries(robotino_bench PRIVATE bondsim::dae bondsim::bondgraph benchmark::benchmark)
  target_compile_definitions(robotino_bench PRIVATE BONDSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  bondsim_target_defaults(robotino_bench)
endif()

if(TARGET bondsim::ui)
  add_executable(robotino_plots robotino_plots.cpp model_file_run.cpp)
  target_link_libraries(robotino_plots PRIVATE bondsim::ui bondsim::dae bondsim::bondgraph)
  # Qt's signals keyword would clash with bondgraph::Document::signals
  target_compile_definitions(robotino_plots PRIVATE QT_NO_KEYWORDS)
  target_compile_definitions(robotino_plots PRIVATE BONDSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  bondsim_target_defaults(robotino_plots)
endif()

# the chain of N library cells: compile, solve, whole process and peak memory against N, by
# running bondsim-cli itself (a CSV, a log-log plot and the growth per decade)
if(TARGET bondsim::ui AND TARGET bondsim-cli)
  add_executable(scale_bench scale_bench.cpp process_timing.cpp)
  target_link_libraries(scale_bench PRIVATE bondsim::ui)
  target_compile_definitions(scale_bench PRIVATE BONDSIM_CLI="$<TARGET_FILE:bondsim-cli>")
  add_dependencies(scale_bench bondsim-cli)
  bondsim_target_defaults(scale_bench)
endif()

# start-up: bondsim-cli --version, info, and a run with --plot, against /bin/true
if(TARGET bondsim-cli)
  add_executable(startup_bench startup_bench.cpp process_timing.cpp)
  target_compile_definitions(startup_bench PRIVATE BONDSIM_CLI="$<TARGET_FILE:bondsim-cli>"
    BONDSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  add_dependencies(startup_bench bondsim-cli bondsim_cli_plot)
  bondsim_target_defaults(startup_bench)
endif()
