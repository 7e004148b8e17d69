# bondsim3d: the viewer. The window classes live in a library the tests link.
set(CMAKE_AUTOMOC ON)
set(CMAKE_AUTORCC ON)
add_library(bondsim3d_app STATIC
  src/camera_rig.cpp
  src/command_line.cpp
  src/follow_target.cpp
  src/frame_gate.cpp
  src/headless.cpp
  src/insert_choices.cpp
  src/insert_dialog.cpp
  src/angle_turns.cpp
  src/joints_dock.cpp
  src/live_scene.cpp
  src/main_window.cpp
  src/main_window_controls.cpp
  src/main_window_files.cpp
  src/main_window_follow.cpp
  src/main_window_video.cpp
  src/viewer_palette.cpp
  src/video_dialog.cpp
  src/view_screenshot.cpp
  src/video_recording.cpp
  src/probes_dock.cpp
  src/sample_scene.cpp
  src/serve_session.cpp
  src/pipe_controller.cpp
  src/playback_menu.cpp
  src/driven_marker.cpp
  src/scene_document.cpp
  src/scene_view.cpp
  src/time_readout.cpp
  src/tree_commands.cpp
  src/tree_editor.cpp
  src/tree_pane.cpp
  src/urdf_import_command.cpp
  src/xml_highlighter.cpp
  resources/bondsim3d.qrc)
target_include_directories(bondsim3d_app PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(bondsim3d_app PUBLIC
  bondsim::ui bondsim::render bondsim::scene bondsim::ipc bondsim::files Qt6::Widgets Qt6::Test)
target_compile_definitions(bondsim3d_app PUBLIC BONDSIM_VERSION="${PROJECT_VERSION}")
bondsim_target_defaults(bondsim3d_app)

add_executable(bondsim3d main.cpp)
target_link_libraries(bondsim3d PRIVATE bondsim3d_app)
bondsim_target_defaults(bondsim3d)
vtk_module_autoinit(TARGETS bondsim3d MODULES ${VTK_LIBRARIES})
