# app-level tests: the programs' command lines and main windows
bondsim_add_gtest(cli_options_test
  SOURCES cli_options_test.cpp csv_writer_test.cpp run_options_test.cpp
  LIBS bondsim_cli_app bondsim_test_support
  LABELS unit)
target_compile_definitions(cli_options_test PRIVATE BONDSIM_CLI="$<TARGET_FILE:bondsim-cli>")
add_dependencies(cli_options_test bondsim-cli)

bondsim_add_gui_gtest(bondsim3d_screenshot_test
  SOURCES bondsim3d_screenshot_test.cpp
  LIBS bondsim::render bondsim_test_support
  LABELS e2e)
target_compile_definitions(bondsim3d_screenshot_test PRIVATE
  BONDSIM3D="$<TARGET_FILE:bondsim3d>"
  FIXTURES="${CMAKE_CURRENT_SOURCE_DIR}/data")
add_dependencies(bondsim3d_screenshot_test bondsim3d)

bondsim_add_qtest(bondsim3d_main_window_test
  SOURCES bondsim3d_main_window_test.cpp
  LIBS bondsim3d_app
  LABELS e2e)
target_compile_definitions(bondsim3d_main_window_test PRIVATE FIXTURES="${CMAKE_CURRENT_SOURCE_DIR}/data")

bondsim_add_qtest(bondsim_window_test
  SOURCES bondsim_window_test.cpp
  LIBS bondsim_modeller_app
  LABELS e2e)

# File > Export Diagram (SVG parses, PDF and PNG written) and the View menu's docks
bondsim_add_qtest(bondsim_export_test
  SOURCES bondsim_export_test.cpp tutorial_images.cpp
  LIBS bondsim_modeller_app
  LABELS e2e)

# the canvas's view: fit on open, kept fitted, one view per document
bondsim_add_qtest(bondsim_view_test
  SOURCES bondsim_view_test.cpp
  LIBS bondsim_modeller_app
  LABELS e2e)

# every diagram under models/ as drawn: no overlapping boxes or labels; Model > Arrange
bondsim_add_qtest(bondsim_layout_test
  SOURCES bondsim_layout_test.cpp
  LIBS bondsim_modeller_app
  LABELS e2e)

bondsim_add_gtest(cli_examples_test
  SOURCES cli_examples_test.cpp
  LIBS bondsim_test_support
  LABELS e2e)
target_compile_definitions(cli_examples_test PRIVATE BONDSIM_CLI="$<TARGET_FILE:bondsim-cli>")
add_dependencies(cli_examples_test bondsim-cli)

# bondsim-cli arrange: the modeller's Model > Arrange for whole files
bondsim_add_gtest(cli_arrange_test
  SOURCES cli_arrange_test.cpp
  LIBS bondsim::bondgraph bondsim::diagram bondsim_test_support
  LABELS e2e)
target_compile_definitions(cli_arrange_test PRIVATE BONDSIM_CLI="$<TARGET_FILE:bondsim-cli>")
add_dependencies(cli_arrange_test bondsim-cli)

bondsim_add_gtest(cli_hybrid_test
  SOURCES cli_hybrid_test.cpp
  LIBS bondsim_test_support
  LABELS e2e)
target_compile_definitions(cli_hybrid_test PRIVATE BONDSIM_CLI="$<TARGET_FILE:bondsim-cli>")
add_dependencies(cli_hybrid_test bondsim-cli)

bondsim_add_gtest(cli_energy_test
  SOURCES cli_energy_test.cpp
  LIBS bondsim_test_support
  LABELS e2e)
target_compile_definitions(cli_energy_test PRIVATE BONDSIM_CLI="$<TARGET_FILE:bondsim-cli>")
add_dependencies(cli_energy_test bondsim-cli)

bondsim_add_gtest(cli_change_test
  SOURCES cli_change_test.cpp
  LIBS bondsim_test_support
  LABELS e2e)
target_compile_definitions(cli_change_test PRIVATE BONDSIM_CLI="$<TARGET_FILE:bondsim-cli>")
add_dependencies(cli_change_test bondsim-cli)

bondsim_add_gtest(cli_nonfinite_test
  SOURCES cli_nonfinite_test.cpp
  LIBS bondsim_test_support
  LABELS e2e)
target_compile_definitions(cli_nonfinite_test PRIVATE BONDSIM_CLI="$<TARGET_FILE:bondsim-cli>")
add_dependencies(cli_nonfinite_test bondsim-cli)

bondsim_add_gtest(cli_connect_test
  SOURCES cli_connect_test.cpp
  LIBS bondsim_test_support bondsim::ipc
  LABELS ipc e2e)
target_compile_definitions(cli_connect_test PRIVATE
  BONDSIM_CLI="$<TARGET_FILE:bondsim-cli>"
  LINK_VIEWER="$<TARGET_FILE:link_viewer>")
add_dependencies(cli_connect_test bondsim-cli link_viewer)

bondsim_add_gtest(bondsim3d_probes_test
  SOURCES bondsim3d_probes_test.cpp
  LIBS bondsim::scene bondsim_test_support
  LABELS e2e)
target_compile_definitions(bondsim3d_probes_test PRIVATE BONDSIM3D="$<TARGET_FILE:bondsim3d>")
add_dependencies(bondsim3d_probes_test bondsim3d)

bondsim_add_qtest(bondsim3d_tree_edit_test
  SOURCES bondsim3d_tree_edit_test.cpp
  LIBS bondsim3d_app
  LABELS e2e)
target_compile_definitions(bondsim3d_tree_edit_test PRIVATE FIXTURES="${CMAKE_CURRENT_SOURCE_DIR}/data")

bondsim_add_qtest(bondsim3d_live_edit_test
  SOURCES bondsim3d_live_edit_test.cpp
  LIBS bondsim3d_app
  LABELS e2e)

bondsim_add_gtest(bondsim3d_playback_test
  SOURCES bondsim3d_playback_test.cpp
  LIBS bondsim3d_app bondsim_test_support
  LABELS unit)

bondsim_add_gtest(bondsim3d_tree_commands_test
  SOURCES bondsim3d_tree_commands_test.cpp
  LIBS bondsim3d_app
  LABELS unit)

bondsim_add_gui_gtest(bondsim3d_live_parameter_test
  SOURCES bondsim3d_live_parameter_test.cpp
  LIBS bondsim_test_support
  LABELS ipc e2e)
target_compile_definitions(bondsim3d_live_parameter_test PRIVATE
  BONDSIM_CLI="$<TARGET_FILE:bondsim-cli>"
  BONDSIM3D="$<TARGET_FILE:bondsim3d>")
add_dependencies(bondsim3d_live_parameter_test bondsim-cli bondsim3d)

bondsim_add_gui_gtest(bondsim3d_serve_test
  SOURCES bondsim3d_serve_test.cpp
  LIBS bondsim_test_support
  LABELS ipc e2e)
target_compile_definitions(bondsim3d_serve_test PRIVATE
  BONDSIM_CLI="$<TARGET_FILE:bondsim-cli>"
  BONDSIM3D="$<TARGET_FILE:bondsim3d>")
add_dependencies(bondsim3d_serve_test bondsim-cli bondsim3d)

bondsim_add_qtest(bondsim3d_pipe_test
  SOURCES bondsim3d_pipe_test.cpp
  LIBS bondsim3d_app
  LABELS ipc e2e)
target_compile_definitions(bondsim3d_pipe_test PRIVATE
  DATA="${CMAKE_CURRENT_SOURCE_DIR}/data"
  BONDSIM_CLI="$<TARGET_FILE:bondsim-cli>")
add_dependencies(bondsim3d_pipe_test bondsim-cli)

# View > Save Screenshot; one shortcut scheme across the viewer and the modeller
# View > Follow, Follow Settings and the live coloured trace
bondsim_add_qtest(bondsim3d_follow_test
  SOURCES bondsim3d_follow_test.cpp
  LIBS bondsim3d_app
  LABELS ipc e2e)
target_compile_definitions(bondsim3d_follow_test PRIVATE BONDSIM_CLI="$<TARGET_FILE:bondsim-cli>")
add_dependencies(bondsim3d_follow_test bondsim-cli)

bondsim_add_qtest(bondsim3d_view_menu_test
  SOURCES bondsim3d_view_menu_test.cpp
  LIBS bondsim3d_app bondsim_modeller_app
  LABELS e2e)

# the viewer on a dark and a light palette; BONDSIM_DOC_IMAGES=DIR writes viewer_dark.png
bondsim_add_qtest(bondsim3d_palette_test
  SOURCES bondsim3d_palette_test.cpp
  LIBS bondsim3d_app
  LABELS e2e)

bondsim_add_qtest(bondsim3d_playback_pipe_test
  SOURCES bondsim3d_playback_pipe_test.cpp
  LIBS bondsim3d_app
  LABELS ipc e2e)
target_compile_definitions(bondsim3d_playback_pipe_test PRIVATE
  DATA="${CMAKE_CURRENT_SOURCE_DIR}/data"
  BONDSIM_CLI="$<TARGET_FILE:bondsim-cli>")
add_dependencies(bondsim3d_playback_pipe_test bondsim-cli)

# the viewer's File > Start Video / End Video with a real simulator, checked with ffprobe
bondsim_add_qtest(bondsim3d_video_record_test
  SOURCES bondsim3d_video_record_test.cpp
  LIBS bondsim3d_app bondsim_video_probe
  LABELS e2e render)
target_include_directories(bondsim3d_video_record_test PRIVATE ${PROJECT_SOURCE_DIR}/tests/render)
target_compile_definitions(bondsim3d_video_record_test PRIVATE
  BONDSIM_CLI="$<TARGET_FILE:bondsim-cli>"
  BONDSIM3D="$<TARGET_FILE:bondsim3d>")
add_dependencies(bondsim3d_video_record_test bondsim-cli bondsim3d)

# File > Start Video at the live view's size: the view's own frames, fallback when resized
bondsim_add_qtest(bondsim3d_video_live_test
  SOURCES bondsim3d_video_live_test.cpp
  LIBS bondsim3d_app bondsim_video_probe
  LABELS e2e render)
target_include_directories(bondsim3d_video_live_test PRIVATE ${PROJECT_SOURCE_DIR}/tests/render)
target_compile_definitions(bondsim3d_video_live_test PRIVATE BONDSIM_CLI="$<TARGET_FILE:bondsim-cli>")
add_dependencies(bondsim3d_video_live_test bondsim-cli)

# bondsim3d --serve --record with --time-stamp and --trace, driven by bondsim-cli
bondsim_add_gui_gtest(bondsim3d_video_serve_test
  SOURCES bondsim3d_video_serve_test.cpp
  LIBS bondsim_video_probe bondsim_test_support
  LABELS e2e render)
target_include_directories(bondsim3d_video_serve_test PRIVATE ${PROJECT_SOURCE_DIR}/tests/render)
target_compile_definitions(bondsim3d_video_serve_test PRIVATE
  BONDSIM_CLI="$<TARGET_FILE:bondsim-cli>"
  BONDSIM3D="$<TARGET_FILE:bondsim3d>")
add_dependencies(bondsim3d_video_serve_test bondsim-cli bondsim3d)

# the modeller: editing, hierarchy, undo, files, build, run and plots (QTest, offscreen or Xvfb)
bondsim_add_qtest(bondsim_run_test
  SOURCES bondsim_run_test.cpp
  LIBS bondsim_modeller_app
  LABELS e2e)

bondsim_add_qtest(bondsim_editor_test
  SOURCES bondsim_editor_test.cpp
  LIBS bondsim_modeller_app
  LABELS e2e)

# scripts/modeller-images.sh takes every picture of docs/modeller.md from the apps
# every picture of docs/modeller.md, a realtime 50 s Robotino run among them: about 130 s beside
# a build, past 300 s beside stress-ng
bondsim_add_qtest(modeller_images_test
  SOURCES modeller_images_test.cpp tutorial_images.cpp
  LIBS Qt6::Gui
  LABELS e2e
  TIMEOUT 900)
add_dependencies(modeller_images_test bondsim bondsim3d)
# `cmake --build build/ci --target modeller-images` rewrites docs/images/modeller_*.png
add_custom_target(modeller-images
  COMMAND ${PROJECT_SOURCE_DIR}/cmake/run-with-display.sh
          ${PROJECT_SOURCE_DIR}/scripts/modeller-images.sh ${PROJECT_BINARY_DIR}
          ${PROJECT_SOURCE_DIR}/docs/images
  DEPENDS bondsim bondsim3d
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
  COMMENT "Taking the screenshots of docs/modeller.md into docs/images"
  USES_TERMINAL)

# the window's look: the canvas's share of a 1280x800 window, a dark palette
bondsim_add_qtest(bondsim_look_test
  SOURCES bondsim_look_test.cpp
  LIBS bondsim_modeller_app
  LABELS e2e)

# the variables browser: a run's variables by component, check boxes choosing the curves
bondsim_add_qtest(bondsim_variables_test
  SOURCES bondsim_variables_test.cpp
  LIBS bondsim_modeller_app
  LABELS e2e)

bondsim_add_qtest(bondsim_plot_widget_test
  SOURCES bondsim_plot_widget_test.cpp
  LIBS bondsim::ui
  LABELS e2e)
target_compile_definitions(bondsim_run_test PRIVATE BONDSIM_APP="$<TARGET_FILE:bondsim>")
add_dependencies(bondsim_run_test bondsim)

# the modeller connected to a real headless viewer (bondsim3d --serve)
bondsim_add_qtest(bondsim_connect_test
  SOURCES bondsim_connect_test.cpp
  LIBS bondsim_modeller_app
  LABELS ipc e2e)
target_compile_definitions(bondsim_connect_test PRIVATE BONDSIM3D="$<TARGET_FILE:bondsim3d>")
add_dependencies(bondsim_connect_test bondsim3d)

# the Probe feedback tab: the Robotino in realtime against a real bondsim3d --serve
bondsim_add_qtest(bondsim_probe_feedback_test
  SOURCES bondsim_probe_feedback_test.cpp
  LIBS bondsim_modeller_app
  LABELS ipc e2e)
target_compile_definitions(bondsim_probe_feedback_test PRIVATE BONDSIM3D="$<TARGET_FILE:bondsim3d>")
add_dependencies(bondsim_probe_feedback_test bondsim3d)

# the Parameters dock: live parameters in a realtime run against a real headless viewer
bondsim_add_qtest(bondsim_live_parameters_test
  SOURCES bondsim_live_parameters_test.cpp
  LIBS bondsim_modeller_app
  LABELS ipc e2e)
target_compile_definitions(bondsim_live_parameters_test PRIVATE BONDSIM3D="$<TARGET_FILE:bondsim3d>")
add_dependencies(bondsim_live_parameters_test bondsim3d)

# the flagship from the GUI: the full 50 s Robotino run and its path plot
bondsim_add_qtest(bondsim_robotino_test
  SOURCES bondsim_robotino_test.cpp
  LIBS bondsim_modeller_app
  LABELS e2e)

bondsim_add_gtest(bondsim3d_urdf_test
  SOURCES bondsim3d_urdf_test.cpp
  LIBS bondsim_test_support
  LABELS e2e)
target_compile_definitions(bondsim3d_urdf_test PRIVATE BONDSIM3D="$<TARGET_FILE:bondsim3d>")
add_dependencies(bondsim3d_urdf_test bondsim3d)

bondsim_add_gui_gtest(arm3_connected_test
  SOURCES arm3_connected_test.cpp
  LIBS bondsim_test_support
  LABELS ipc e2e)
target_compile_definitions(arm3_connected_test PRIVATE
  BONDSIM_CLI="$<TARGET_FILE:bondsim-cli>"
  BONDSIM3D="$<TARGET_FILE:bondsim3d>")
add_dependencies(arm3_connected_test bondsim-cli bondsim3d)

# bondsim-cli sweep and collect: the pieces, then the program with GNU parallel and Slurm
bondsim_add_gtest(cli_sweep_unit_test
  SOURCES sweep_spec_test.cpp
  LIBS bondsim_cli_app
  LABELS unit)

bondsim_add_gtest(cli_sweep_test
  SOURCES cli_sweep_test.cpp
  LIBS bondsim_test_support
  LABELS e2e)
target_compile_definitions(cli_sweep_test PRIVATE BONDSIM_CLI="$<TARGET_FILE:bondsim-cli>")
add_dependencies(cli_sweep_test bondsim-cli)

# docs/elements.md and its examples in docs/elements/
bondsim_add_gtest(element_examples_test
  SOURCES element_examples_test.cpp
  LIBS bondsim::bondgraph bondsim_test_support
  LABELS e2e)
target_compile_definitions(element_examples_test PRIVATE BONDSIM_CLI="$<TARGET_FILE:bondsim-cli>")
add_dependencies(element_examples_test bondsim-cli)

# docs/tutorial.md: the DC motor speed loop drawn from an empty model, built, run and plotted,
# then driving a one-joint scene recorded to MP4; it takes the tutorial's screenshots
bondsim_add_qtest(bondsim_tutorial_test
  SOURCES bondsim_tutorial_test.cpp tutorial_images.cpp
  LIBS bondsim_modeller_app bondsim_video_probe
  LABELS e2e
  TIMEOUT 900)
target_include_directories(bondsim_tutorial_test PRIVATE ${PROJECT_SOURCE_DIR}/tests/render)
target_compile_definitions(bondsim_tutorial_test PRIVATE
  BONDSIM_CLI="$<TARGET_FILE:bondsim-cli>"
  BONDSIM3D="$<TARGET_FILE:bondsim3d>")
add_dependencies(bondsim_tutorial_test bondsim-cli bondsim3d)
# `cmake --build build/ci --target tutorial-images` rewrites docs/images/tutorial_*.png
add_custom_target(tutorial-images
  COMMAND ${CMAKE_COMMAND} -E env BONDSIM_DOC_IMAGES=${PROJECT_SOURCE_DIR}/docs/images
          ${PROJECT_SOURCE_DIR}/cmake/run-with-display.sh $<TARGET_FILE:bondsim_tutorial_test>
  DEPENDS bondsim_tutorial_test
  WORKING_DIRECTORY ${PROJECT_BINARY_DIR}
  COMMENT "Taking the screenshots of docs/tutorial.md into docs/images"
  USES_TERMINAL)

# the causal strokes a Build draws on the bonds (the RLC circuit, derivative causality, word-model
# ports, hidden by an edit)
bondsim_add_qtest(bondsim_power_flow_test
  SOURCES bondsim_power_flow_test.cpp
  LIBS bondsim_modeller_app
  LABELS e2e)

bondsim_add_qtest(bondsim_causal_strokes_test
  SOURCES bondsim_causal_strokes_test.cpp
  LIBS bondsim_modeller_app
  LABELS e2e)
