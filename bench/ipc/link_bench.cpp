// bench_ipc_link: a whole connected session through the session layer, fast (lock-step) pacing:
// hello, binding, 1000 frames of 12 joints answered with 4 probes, bye. A forked child runs a
// ViewerLink that answers at once (no rendering). Prints the wall time per session and the
// median and p99 round trip beside the goals (10 s, 50 µs); then realtime sessions at 200 FPS
// and which reply is held after each frame. Numbers only: nothing is asserted.
#include <benchmark/benchmark.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "bondsim/ipc/binding.h"
#include "bondsim/ipc/channel_name.h"
#include "bondsim/ipc/pacing.h"
#include "bondsim/ipc/simulator_link.h"
#include "bondsim/ipc/viewer_link.h"

namespace ipc = bondsim::ipc;
using std::chrono::milliseconds;

namespace {

constexpr int kFrames = 1000;
constexpr int kJoints = 12;
constexpr int kProbes = 4;

ipc::SceneNames benchScene() {
  ipc::SceneNames scene;
  for (int j = 0; j < kJoints; ++j) scene.joints.push_back("robot/joint" + std::to_string(j));
  for (int p = 0; p < kProbes; ++p) scene.probes.push_back("probe" + std::to_string(p));
  return scene;
}

// the child: a viewer that poses nothing and answers every frame at once, until killed
[[noreturn]] void serveSessions(const std::string& name) {
  try {
    const ipc::SceneNames scene = benchScene();
    ipc::ViewerLink link(
        name, ipc::ViewerHandlers{[&](const ipc::Hello& h) { return ipc::bindToScene(h, scene); },
                                  [](const ipc::Frame& f) {
                                    std::vector<ipc::ProbePoint> points;
                                    for (int p = 0; p < kProbes; ++p) {
                                      points.push_back({f.jointValues[0], f.time, 1.0 * p});
                                    }
                                    return points;
                                  },
                                  {}});
    while (true) (void)link.poll(milliseconds(100));
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_ipc_link child: %s\n", e.what());
  }
  ::_exit(5);
}

std::string gChannel;
std::vector<double> gSessionSeconds;  // wall time of each whole session, s
std::vector<double> gRoundTrips;      // every frame's round trip, s

void BM_FastSession1000Frames(benchmark::State& state) {
  ipc::Hello hello{"bench", 0, benchScene().joints, benchScene().probes, "", "", 0.0, 0.0};
  std::vector<double> values(kJoints, 0.0);
  for (auto _ : state) {
    const auto start = std::chrono::steady_clock::now();
    try {
      ipc::SimulatorLink link = ipc::SimulatorLink::connect(gChannel, hello, milliseconds(5000));
      ipc::FramePacer pacer(
          link, ipc::PacingOptions{20.0, ipc::PacingMode::Fast, ipc::ViewerLossPolicy::Stop});
      for (int k = 0; k < kFrames; ++k) {
        const double t = ipc::frameTime(k, 20.0);
        for (int j = 0; j < kJoints; ++j) values[j] = t + 0.001 * j;
        if (pacer.atOutput(t, values) == ipc::PaceAction::Stop) {
          state.SkipWithError(link.lostReason().c_str());
          return;
        }
      }
      (void)pacer.finish();
      link.close();
      gRoundTrips.insert(gRoundTrips.end(), link.roundTrips().begin(), link.roundTrips().end());
    } catch (const std::exception& e) {
      state.SkipWithError(e.what());
      return;
    }
    gSessionSeconds.push_back(
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  }
}

BENCHMARK(BM_FastSession1000Frames)->Iterations(5)->Unit(benchmark::kMillisecond);

// realtime: 200 frames at 200 FPS (1 s of wall time each). After each frame's atOutput the bench
// notes how many frames the held reply is behind the frame just sent (0: its own reply) and how
// much longer than 1 s the session took. Only the pacer's public calls are used, so the same
// file measures an older FramePacer too.
constexpr int kRealtimeFrames = 200;
constexpr double kRealtimeFps = 200.0;
std::vector<double> gRealtimeSeconds;     // wall time of each realtime session, s
std::vector<long> gHeldBehind;            // per frame: frames between it and the reply held
std::vector<double> gRealtimeRoundTrips;  // s

void BM_RealtimeSession200Frames(benchmark::State& state) {
  ipc::Hello hello{"bench", 0, benchScene().joints, benchScene().probes, "", "", 0.0, 0.0};
  std::vector<double> values(kJoints, 0.0);
  for (auto _ : state) {
    try {
      ipc::SimulatorLink link = ipc::SimulatorLink::connect(gChannel, hello, milliseconds(5000));
      ipc::FramePacer pacer(link, ipc::PacingOptions{kRealtimeFps, ipc::PacingMode::Realtime,
                                                     ipc::ViewerLossPolicy::Stop});
      const auto start = std::chrono::steady_clock::now();
      for (int k = 0; k < kRealtimeFrames; ++k) {
        const double t = ipc::frameTime(k, kRealtimeFps);
        for (int j = 0; j < kJoints; ++j) values[j] = t + 0.001 * j;
        if (pacer.atOutput(t, values) == ipc::PaceAction::Stop) {
          state.SkipWithError(link.lostReason().c_str());
          return;
        }
        const auto& reply = link.lastReply();
        gHeldBehind.push_back(reply ? k - std::lround(reply->frameTime * kRealtimeFps) : k + 1);
      }
      gRealtimeSeconds.push_back(
          std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
      (void)pacer.finish();
      link.close();
      gRealtimeRoundTrips.insert(gRealtimeRoundTrips.end(), link.roundTrips().begin(),
                                 link.roundTrips().end());
    } catch (const std::exception& e) {
      state.SkipWithError(e.what());
      return;
    }
  }
}

BENCHMARK(BM_RealtimeSession200Frames)->Iterations(3)->Unit(benchmark::kMillisecond);

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  gChannel = "bench-link-" + std::to_string(::getpid());
  const pid_t child = ::fork();
  if (child < 0) return 1;
  if (child == 0) serveSessions(gChannel);
  benchmark::RunSpecifiedBenchmarks();
  ::kill(child, SIGKILL);
  ::waitpid(child, nullptr, 0);
  ipc::removeStaleChannel(gChannel);  // the killed child could not remove its queues

  std::sort(gSessionSeconds.begin(), gSessionSeconds.end());
  const double session =
      gSessionSeconds.empty() ? 0.0 : gSessionSeconds[gSessionSeconds.size() / 2];
  const double median = ipc::quantile(gRoundTrips, 0.5) * 1e6;
  const double p99 = ipc::quantile(gRoundTrips, 0.99) * 1e6;
  std::printf("\nfast connected session, %d frames (%d joints, %d probes), %zu sessions:\n",
              kFrames, kJoints, kProbes, gSessionSeconds.size());
  std::printf("  wall time per session: median %8.1f ms   (goal <= 10 s: %5.3f of it)\n",
              session * 1e3, session / 10.0);
  std::printf("  round trip: median %6.1f µs (goal <= 50 µs: %4.2f of it), p99 %6.1f µs\n", median,
              median / 50.0, p99);
  if (!gRealtimeSeconds.empty()) {
    std::sort(gRealtimeSeconds.begin(), gRealtimeSeconds.end());
    long behind[3] = {0, 0, 0};  // 0, 1, 2 or more frames
    for (const long b : gHeldBehind) ++behind[std::clamp(b, 0L, 2L)];
    std::printf("\nrealtime session, %d frames at %.0f FPS, %zu sessions:\n", kRealtimeFrames,
                kRealtimeFps, gRealtimeSeconds.size());
    std::printf("  wall time per session: median %7.1f ms (ideal %.1f ms)\n",
                gRealtimeSeconds[gRealtimeSeconds.size() / 2] * 1e3,
                (kRealtimeFrames - 1) / kRealtimeFps * 1e3);
    std::printf("  round trip: median %6.1f µs, p99 %6.1f µs\n",
                ipc::quantile(gRealtimeRoundTrips, 0.5) * 1e6,
                ipc::quantile(gRealtimeRoundTrips, 0.99) * 1e6);
    std::printf("  reply held after sending frame k: its own %ld, frame k-1 %ld, older %ld\n",
                behind[0], behind[1], behind[2]);
  }
  benchmark::Shutdown();
  return gSessionSeconds.empty() ? 1 : 0;
}
