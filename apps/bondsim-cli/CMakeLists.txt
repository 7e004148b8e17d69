# bondsim-cli: the headless runner; its logic lives in a library the tests link
include(GNUInstallDirs)
add_library(bondsim_cli_app STATIC
  src/cli_options.cpp
  src/csv_writer.cpp
  src/run_options.cpp
  src/model_loading.cpp
  src/info_command.cpp
  src/run_command.cpp
  src/plot_output.cpp
  src/plot_loader.cpp
  src/sweep_spec.cpp
  src/sweep_manifest.cpp
  src/sweep_options.cpp
  src/sweep_command.cpp
  src/run_metric.cpp
  src/collect_command.cpp
  src/arrange_command.cpp)
target_include_directories(bondsim_cli_app PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(bondsim_cli_app PUBLIC bondsim::dae bondsim::bondgraph bondsim::diagram bondsim::ipc bondsim::coupling
  bondsim::files bondsim::expr ${CMAKE_DL_LIBS})
# the plot data structs only (plot_data.h has no Qt): the drawing is in the plot module
target_include_directories(bondsim_cli_app PUBLIC ${PROJECT_SOURCE_DIR}/libs/ui/include)
target_compile_definitions(bondsim_cli_app PRIVATE
  BONDSIM_CLI_PLOT_MODULE_NAME="$<TARGET_FILE_NAME:bondsim_cli_plot>"
  BONDSIM_CLI_PLOT_MODULE_BUILD="$<TARGET_FILE:bondsim_cli_plot>"
  BONDSIM_CLI_PLOT_MODULE_INSTALL_DIR="${CMAKE_INSTALL_LIBDIR}/bondsim")
add_dependencies(bondsim_cli_app bondsim_cli_plot)
target_compile_definitions(bondsim_cli_app PUBLIC BONDSIM_VERSION="${PROJECT_VERSION}")
# bondgraph has members named like the Qt keywords (signals)
target_compile_definitions(bondsim_cli_app PRIVATE QT_NO_KEYWORDS)
bondsim_target_defaults(bondsim_cli_app)

# the plot module: Qt Gui and the plot image code, loaded by the CLI only when it draws a PNG, so
# that `bondsim-cli` starts without loading any Qt library
add_library(bondsim_cli_plot MODULE src/plot_module.cpp)
target_link_libraries(bondsim_cli_plot PRIVATE bondsim::ui Qt6::Gui)
target_compile_definitions(bondsim_cli_plot PRIVATE QT_NO_KEYWORDS)
set_target_properties(bondsim_cli_plot PROPERTIES PREFIX "lib" CXX_VISIBILITY_PRESET hidden)
bondsim_target_defaults(bondsim_cli_plot)

add_executable(bondsim-cli main.cpp)
target_link_libraries(bondsim-cli PRIVATE bondsim_cli_app)
bondsim_target_defaults(bondsim-cli)
