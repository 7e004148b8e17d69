# bondsim: the modeller. The window classes live in a library the tests link.
set(CMAKE_AUTOMOC ON)
add_library(bondsim_modeller_app STATIC
  src/arrange_edit.cpp
  src/build_panel.cpp
  src/component_factory.cpp
  src/component_item.cpp
  src/connection_item.cpp
  src/causal_strokes.cpp
  src/power_flow.cpp
  src/power_legend.cpp
  src/diagram_colours.cpp
  src/diagram_export.cpp
  src/diagram_print.cpp
  src/diagram_scene.cpp
  src/diagram_view.cpp
  src/display_info.cpp
  src/document_path.cpp
  src/document_port_item.cpp
  src/document_tab.cpp
  src/edit_command.cpp
  src/free_spot_edit.cpp
  src/library_folder.cpp
  src/model_build.cpp
  src/model_document.cpp
  src/model_edits.cpp
  src/modeller_window.cpp
  src/output_pairs.cpp
  src/palette_entry.cpp
  src/palette_widget.cpp
  src/parameter_dialog.cpp
  src/port_edits.cpp
  src/plot_panel.cpp
  src/probe_feedback.cpp
  src/run_dialog.cpp
  src/run_panel.cpp
  src/parameters_panel.cpp
  src/run_variables.cpp
  src/simulation_worker.cpp
  src/variables_browser.cpp
  src/viewer_messages.cpp)
target_include_directories(bondsim_modeller_app PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(bondsim_modeller_app PUBLIC Qt6::Widgets Qt6::Svg Qt6::PrintSupport bondsim::bondgraph bondsim::diagram bondsim::dae
  bondsim::expr bondsim::coupling bondsim::ui bondsim::files)
target_compile_definitions(bondsim_modeller_app PUBLIC BONDSIM_VERSION="${PROJECT_VERSION}"
  BONDSIM_LIBRARY_DIR="${PROJECT_SOURCE_DIR}/models/library" QT_NO_KEYWORDS)
# the installed model library, relative to the prefix (cmake/BondsimInstall.cmake)
include(GNUInstallDirs)
target_compile_definitions(bondsim_modeller_app PRIVATE
  BONDSIM_DATA_SUBDIR="${CMAKE_INSTALL_DATADIR}/bondsim")
bondsim_target_defaults(bondsim_modeller_app)

add_executable(bondsim main.cpp)
target_link_libraries(bondsim PRIVATE bondsim_modeller_app)
bondsim_target_defaults(bondsim)
