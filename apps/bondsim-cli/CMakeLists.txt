# bondsim-cli: the headless runner; its logic lives in a library the tests link
add_library(bondsim_cli_app STATIC
  src/cli_options.cpp
  src/csv_writer.cpp
  src/run_options.cpp
  src/model_loading.cpp
  src/info_command.cpp
  src/run_command.cpp
  src/plot_output.cpp
  src/sweep_spec.cpp
  src/sweep_manifest.cpp
  src/sweep_options.cpp
  src/sweep_command.cpp
  src/run_metric.cpp
  src/collect_command.cpp
  src/arrange_command.cpp)
target_include_directories(bondsim_cli_app PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(bondsim_cli_app PUBLIC bondsim::dae bondsim::bondgraph bondsim::diagram bondsim::ipc bondsim::coupling bondsim::ui
  bondsim::files bondsim::expr Qt6::Gui)
target_compile_definitions(bondsim_cli_app PUBLIC BONDSIM_VERSION="${PROJECT_VERSION}")
# bondgraph has members named like the Qt keywords (signals)
target_compile_definitions(bondsim_cli_app PRIVATE QT_NO_KEYWORDS)
bondsim_target_defaults(bondsim_cli_app)

add_executable(bondsim-cli main.cpp)
target_link_libraries(bondsim-cli PRIVATE bondsim_cli_app)
bondsim_target_defaults(bondsim-cli)
