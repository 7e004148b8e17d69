# vtk actors for scenes, offscreen rendering, images and MP4 video
bondsim_add_library(render
  SOURCES
    src/rgb_image.cpp
    src/offscreen_renderer.cpp
    src/primitive_actors.cpp
    src/camera_view.cpp
    src/number_text.cpp
    src/scene_actors.cpp
    src/video_encoder.cpp
    src/video_encode_worker.cpp
    src/video_writer.cpp
    src/video_settings_check.cpp
    src/video_file_sync.cpp
    src/video_font.cpp
    src/video_overlay.cpp
    src/colour_scale.cpp
    src/colour_bar.cpp
    src/probe_trace.cpp
    src/follow_camera.cpp
    src/scene_recorder.cpp
  PUBLIC_DEPS ${VTK_LIBRARIES}
  PRIVATE_DEPS bondsim::scene bondsim::files PkgConfig::FFMPEG Threads::Threads)
vtk_module_autoinit(TARGETS bondsim_render MODULES ${VTK_LIBRARIES})
bondsim_keep_gl_driver_loaded(bondsim_render)
