# the follow camera's motion (no display: no rendering)
bondsim_add_gtest(render_follow_test
  SOURCES follow_camera_test.cpp
  LIBS bondsim::render
  LABELS unit)

bondsim_add_gui_gtest(render_offscreen_test
  SOURCES offscreen_renderer_test.cpp rgb_image_test.cpp
  LIBS bondsim::render
  LABELS render)

# video: ffprobe/ffmpeg inspect the files the writer makes
find_program(FFPROBE_PROGRAM ffprobe REQUIRED)
find_program(FFMPEG_PROGRAM ffmpeg REQUIRED)
add_library(bondsim_video_probe STATIC video_probe.cpp)
target_link_libraries(bondsim_video_probe PUBLIC bondsim::render bondsim_test_support GTest::gtest)
target_compile_definitions(bondsim_video_probe PRIVATE
  FFPROBE_PROGRAM="${FFPROBE_PROGRAM}" FFMPEG_PROGRAM="${FFMPEG_PROGRAM}"
  BONDSIM_BINARY_DIR="${PROJECT_BINARY_DIR}")
bondsim_target_defaults(bondsim_video_probe)

add_executable(video_record_helper video_record_helper.cpp)
target_link_libraries(video_record_helper PRIVATE bondsim::render)
bondsim_target_defaults(video_record_helper)

bondsim_add_gtest(render_video_test
  SOURCES video_writer_test.cpp video_writer_errors_test.cpp video_overlay_test.cpp
    video_crash_test.cpp video_flush_test.cpp
  LIBS bondsim_video_probe
  LABELS unit)
target_compile_definitions(render_video_test PRIVATE
  VIDEO_RECORD_HELPER="$<TARGET_FILE:video_record_helper>")
add_dependencies(render_video_test video_record_helper)

bondsim_add_gui_gtest(render_video_scene_test
  SOURCES video_render_test.cpp
  LIBS bondsim_video_probe
  LABELS render)

# the recording side of the viewer: probe trace and scene recorder, rendered under a display
bondsim_add_gui_gtest(render_recorder_test
  SOURCES probe_trace_test.cpp scene_recorder_test.cpp colour_trace_test.cpp
  LIBS bondsim_video_probe bondsim::scene
  LABELS render)

# render baselines: the viewer renders headless, compare_images checks against tests/baselines/
add_executable(compare_images compare_images.cpp)
target_link_libraries(compare_images PRIVATE bondsim::render)
bondsim_target_defaults(compare_images)

set(robotino ${PROJECT_SOURCE_DIR}/models/robotino/Projects/Robotino.xml)
set(render_data ${CMAKE_CURRENT_SOURCE_DIR}/data)
bondsim_add_render_test(robotino_iso
  ARGS --project ${robotino} --set Robotino/Phi=0.5 --camera iso --zoom 5 --size 480x360)
bondsim_add_render_test(robotino_top ARGS --project ${robotino} --camera top --zoom 5 --size 480x360)
bondsim_add_render_test(all_primitives
  ARGS ${render_data}/Objects/AllPrimitives.xml --camera iso --size 480x360)
bondsim_add_render_test(nested_joints
  ARGS ${render_data}/Robots/NestedArm.xml --set NestedArm/Turn=0.7 --set NestedArm/Elbow=-0.6
       --set NestedArm/Reach=0.15 --camera iso --size 480x360)
bondsim_add_render_test(sample_scene ARGS --sample --camera front --size 480x360)

bondsim_add_gtest(render_scene_actors_test
  SOURCES scene_actors_test.cpp compare_images_test.cpp
  LIBS bondsim::render bondsim::scene bondsim_test_support
  LABELS unit)
target_compile_definitions(render_scene_actors_test PRIVATE COMPARE_IMAGES="$<TARGET_FILE:compare_images>")
add_dependencies(render_scene_actors_test compare_images)

bondsim_add_gui_gtest(render_test_runner_test
  SOURCES render_test_runner_test.cpp
  LIBS bondsim_test_support
  LABELS render)
target_compile_definitions(render_test_runner_test PRIVATE
  BONDSIM3D="$<TARGET_FILE:bondsim3d>" COMPARE_IMAGES="$<TARGET_FILE:compare_images>"
  CMAKE_COMMAND="${CMAKE_COMMAND}")
add_dependencies(render_test_runner_test bondsim3d compare_images)
