// per-frame cost of the viewer's recording (SceneRecorder: pose, offscreen render, capture, time
// stamp, probe trace, H.264 on the worker thread, fragmented zero-latency MP4, as File > Start
// Video records) of the Robotino scene at 1280x720, against the same frames without recording;
// prints the overhead per libx264 preset; and the live-view path (SceneRecorder::recordRendered:
// the live view's own 860x700 frame, time stamp, encoding), which has no second render. Needs a
// display:
//   cmake/run-with-display.sh build/release/bench/render/bench_recording [--rounds=N] [--frames=N]
#include <benchmark/benchmark.h>
#include <vtkCamera.h>
#include <vtkRenderer.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "bondsim/render/camera_view.h"
#include "bondsim/render/offscreen_renderer.h"
#include "bondsim/render/scene_actors.h"
#include "bondsim/render/scene_recorder.h"
#include "bondsim/scene/kinematics.h"
#include "bondsim/scene/scene_loader.h"

namespace {

using namespace bondsim;
namespace fs = std::filesystem;

constexpr int kWidth = 1280;  // px
constexpr int kHeight = 720;  // px
constexpr int kFps = 20;      // the Robotino run's frame rate

constexpr int kViewWidth = 860;   // px, the live view in a 1280x800 main window
constexpr int kViewHeight = 700;  // px

// one way of producing the frames
struct Mode {
  const char* name;
  bool video;          // render the 1280x720 video frame offscreen too
  bool record;         // and encode it (else: pose + render only)
  const char* preset;  // libx264 preset when recording
  bool fromLive;       // record the live view's own frame (its size) instead of a second render
};
constexpr auto kModes = std::to_array<Mode>({
    {"live view only, not recording", false, false, "", false},
    {"+ 1280x720 frame, no encoding", true, false, "", false},
    {"+ recording, ultrafast", true, true, "ultrafast", false},
    {"+ recording, superfast", true, true, "superfast", false},
    {"+ recording, veryfast", true, true, "veryfast", false},
    {"+ rec. of live frame, ultrafast", false, true, "ultrafast", true},
});
constexpr int kModeCount = static_cast<int>(kModes.size());

double processCpuSeconds() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

struct Cost {
  double wall = 0.0;   // s per frame
  double cpu = 0.0;    // s per frame, whole process (render, capture, encoder threads)
  double bytes = 0.0;  // file bytes per frame
};

// the Robotino driving a rose-like path: X, Y and Phi at simulated time t
void pose(scene::Kinematics& kin, double t) {
  const double r = 0.8 * std::cos(2.0 * 0.4 * t);
  kin.setJointValues({{"Robotino/X", r * std::cos(0.4 * t)},
                      {"Robotino/Y", r * std::sin(0.4 * t)},
                      {"Robotino/Phi", 0.3 * t}});
  kin.update();
}

// the live view stand-in: its own actors rendered (and read back) at the view's size
struct LiveView {
  render::OffscreenRenderer off{kViewWidth, kViewHeight};
  render::SceneActors actors;
  LiveView(const scene::SceneInstance& scene, const scene::Kinematics& kin) : actors(scene, kin) {
    off.renderer()->SetBackground(0.93, 0.94, 0.96);
    actors.addTo(off.renderer());
    render::applyCameraView(off.renderer(), render::CameraView::Iso);
    off.renderer()->GetActiveCamera()->Zoom(3.0);
    for (int k = 0; k < 3; ++k) (void)off.render();
  }
  // the view's frame, as the widget's frame tap hands it over
  render::RgbImage show(const scene::Kinematics& kin) {
    actors.updateTransforms(kin);
    off.renderer()->ResetCameraClippingRange();
    render::RgbImage frame = off.render();
    if (frame.bytes().empty()) std::abort();
    return frame;
  }
};

// one recording (or not) of `frames` frames from a fresh recorder, as Start Video makes one
Cost run(const Mode& mode, const scene::SceneInstance& scene, int frames, int round) {
  scene::Kinematics kin(scene);
  LiveView view(scene, kin);
  render::RecordingOverlays overlays;
  overlays.traceProbe = scene.findProbe("Robotino/center");
  // recording the live view's frame: a video of the view's size
  const int width = mode.fromLive ? kViewWidth : kWidth;
  const int height = mode.fromLive ? kViewHeight : kHeight;
  render::SceneRecorder recorder(scene, kin, width, height, overlays);
  recorder.setBackground({0.93, 0.94, 0.96});
  render::applyCameraView(recorder.renderer(), render::CameraView::Iso);
  recorder.renderer()->GetActiveCamera()->Zoom(3.0);
  for (int k = 0; k < 3; ++k) (void)recorder.render(0.0);  // shaders and buffers warm
  const fs::path file = fs::temp_directory_path() / "bondsim_bench_recording.mp4";
  if (mode.record) {
    render::VideoSettings settings;
    settings.preset = mode.preset;
    settings.fragmented = true;
    settings.zeroLatency = true;
    recorder.open(file, kFps, settings);
  }
  const auto wall0 = std::chrono::steady_clock::now();
  const double cpu0 = processCpuSeconds();
  for (int k = 0; k < frames; ++k) {
    const double t = (round * frames + k) / static_cast<double>(kFps);
    pose(kin, t);
    render::RgbImage shown = view.show(kin);
    if (mode.fromLive) {
      recorder.recordRendered(kin, std::move(shown), t);
    } else if (mode.record) {
      recorder.record(kin, t);
    } else if (mode.video) {
      recorder.pose(kin);
      render::RgbImage image = recorder.render(t);
      if (image.bytes().empty()) std::abort();
    }
  }
  if (mode.record) recorder.video().close();
  Cost cost;
  cost.wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count() / frames;
  cost.cpu = (processCpuSeconds() - cpu0) / frames;
  if (mode.record) {
    cost.bytes = static_cast<double>(fs::file_size(file)) / frames;
    std::error_code ignored;
    fs::remove(file, ignored);
  }
  return cost;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 == 1 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

const scene::SceneInstance& robotino() {
  static const scene::SceneInstance scene =
      scene::loadScene(fs::path(BONDSIM_SOURCE_DIR) / "models/robotino/Projects/Robotino.xml");
  return scene;
}

// Google Benchmark's view of one mode: the best wall time per frame over its iterations
void BM_RecordRobotino(benchmark::State& state) {
  const Mode& mode = kModes[static_cast<std::size_t>(state.range(0))];
  double best = 1e9;
  for (auto _ : state) best = std::min(best, run(mode, robotino(), 20, 0).wall);
  state.counters["ms_per_frame"] = 1e3 * best;
  state.SetLabel(mode.name);
}
BENCHMARK(BM_RecordRobotino)
    ->DenseRange(0, kModeCount - 1)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1)
    ->UseRealTime();

int argValue(int argc, char** argv, const std::string& prefix, int fallback) {
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg.rfind(prefix, 0) == 0) return std::max(1, std::atoi(arg.c_str() + prefix.size()));
  }
  return fallback;
}

}  // namespace

int main(int argc, char** argv) {
  const int rounds = argValue(argc, argv, "--rounds=", 5);
  const int frames = argValue(argc, argv, "--frames=", 40);
  // --rounds=N and --frames=N (ours) are taken out before Google Benchmark sees the arguments
  int kept = 1;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg.rfind("--rounds=", 0) != 0 && arg.rfind("--frames=", 0) != 0) argv[kept++] = argv[i];
  }
  argc = kept;
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  const scene::SceneInstance& scene = robotino();

  // the modes side by side, round after round, so machine load hits all of them alike; ratios
  // are taken within a round, then the median over rounds
  std::array<std::vector<double>, kModeCount> wall, cpu, wallRatio, cpuRatio, encodeRatio, bytes;
  for (int r = 0; r < rounds; ++r) {
    std::array<Cost, kModeCount> round;
    for (int m = 0; m < kModeCount; ++m) round[m] = run(kModes[m], scene, frames, r);
    for (int m = 0; m < kModeCount; ++m) {
      wall[m].push_back(round[m].wall);
      cpu[m].push_back(round[m].cpu);
      bytes[m].push_back(round[m].bytes);
      wallRatio[m].push_back(round[m].wall / round[0].wall);
      cpuRatio[m].push_back(round[m].cpu / round[0].cpu);
      // the live frame path's only addition to its rendered frame is the encoding
      encodeRatio[m].push_back(round[m].cpu / round[kModes[m].fromLive ? 0 : 1].cpu);
    }
  }
  std::printf(
      "Robotino (%zu visuals) at %dx%d, %d frames per recording, %d interleaved rounds "
      "(medians)\n",
      scene.visuals.size(), kWidth, kHeight, frames, rounds);
  std::printf("%-31s %8s %8s %9s %9s %10s %9s %7s\n", "", "wall ms", "cpu ms", "wall ovh",
              "cpu ovh", "encode ovh", "kB/frame", "Mbit/s");
  for (int m = 0; m < kModeCount; ++m) {
    std::printf("%-31s %8.1f %8.1f %+8.0f%% %+8.0f%% %+9.0f%% %9.1f %7.2f\n", kModes[m].name,
                1e3 * median(wall[m]), 1e3 * median(cpu[m]), 100.0 * (median(wallRatio[m]) - 1.0),
                100.0 * (median(cpuRatio[m]) - 1.0), 100.0 * (median(encodeRatio[m]) - 1.0),
                median(bytes[m]) / 1e3, median(bytes[m]) * 8.0 * kFps / 1e6);
  }
  std::printf(
      "live view: %dx%d; ovh = per-frame cost / 'live view only' - 1 (what recording adds in the "
      "viewer);\nencode ovh = cpu / '+ 1280x720 frame, no encoding' - 1 (what encoding adds to a "
      "rendered video frame, for the live frame: / 'live view only' - 1); same round, median; "
      "the goal is <= +20%%\n",
      kViewWidth, kViewHeight);
  return 0;
}
