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
