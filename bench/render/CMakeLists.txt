# bench_video: per-frame cost of offscreen render + capture, with and without MP4 encoding
# (needs a display: cmake/run-with-display.sh build/<preset>/bench/render/bench_video)
if(NOT benchmark_FOUND)
  message(STATUS "Google Benchmark not found: bench_video is skipped")
  return()
endif()
add_executable(bench_video video_bench.cpp)
target_link_libraries(bench_video PRIVATE bondsim::render benchmark::benchmark)
bondsim_target_defaults(bench_video)

# bench_recording: the viewer's recording (SceneRecorder) of the Robotino scene at 1280x720,
# per libx264 preset, against the same frames without recording
add_executable(bench_recording recording_bench.cpp)
target_link_libraries(bench_recording PRIVATE bondsim::render bondsim::scene benchmark::benchmark)
target_compile_definitions(bench_recording PRIVATE BONDSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
bondsim_target_defaults(bench_recording)

# bench_headless_gl: one OpenGL frame through OSMesa (no X) and through GLX on Xvfb, both
# Mesa llvmpipe; built when libosmesa6-dev is installed
find_library(BONDSIM_OSMESA OSMesa)
find_package(X11)
find_package(OpenGL COMPONENTS OpenGL GLX)
if(BONDSIM_OSMESA AND X11_FOUND AND TARGET OpenGL::GLX)
  add_executable(bench_headless_gl headless_gl_bench.cpp)
  target_link_libraries(bench_headless_gl PRIVATE ${BONDSIM_OSMESA} OpenGL::GLX OpenGL::OpenGL
                        X11::X11)
  bondsim_target_defaults(bench_headless_gl)
else()
  message(STATUS "OSMesa, X11 or GLX not found: bench_headless_gl is skipped")
endif()
