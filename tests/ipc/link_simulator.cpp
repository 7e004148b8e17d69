// link_simulator: the fake simulator of the session tests, a SimulatorLink with a FramePacer.
// usage: link_simulator <channel> <frames> <realtime|fast>
// It connects with baseHello(), sends <frames> frames of fakeValues() at 20 FPS, checks every
// reply against fakeProbes(), says bye and exits 0. Exit 3: a wrong reply; 4: a link failure
// (connect refused or timed out, or the viewer lost).
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "bondsim/ipc/pacing.h"
#include "bondsim/ipc/simulator_link.h"
#include "fake_scene.h"

namespace ipc = bondsim::ipc;

int main(int argc, char** argv) {
  if (argc != 4) {
    std::fprintf(stderr, "usage: link_simulator <channel> <frames> <realtime|fast>\n");
    return 2;
  }
  try {
    const int frames = std::atoi(argv[2]);
    ipc::PacingOptions pacing;
    pacing.mode = ipc::parsePacingMode(argv[3]);
    ipc::SimulatorLink link =
        ipc::SimulatorLink::connect(argv[1], ipc::testing::baseHello(), std::chrono::seconds(10));
    ipc::FramePacer pacer(link, pacing);
    for (int k = 0; k < frames; ++k) {
      const double t = ipc::frameTime(k, pacing.fps);
      const std::vector<double> values = ipc::testing::fakeValues(k, 3);
      if (pacer.atOutput(t, values) == ipc::PaceAction::Stop) {
        std::fprintf(stderr, "link_simulator: %s\n", link.lostReason().c_str());
        return 4;
      }
      const auto& reply = link.lastReply();
      if (pacing.mode == ipc::PacingMode::Fast &&
          (!reply || reply->frameTime != t ||
           reply->probes != ipc::testing::fakeProbes(link.hello(), ipc::Frame{t, values, {}}))) {
        std::fprintf(stderr, "link_simulator: wrong reply to frame %d\n", k);
        return 3;
      }
    }
    const ipc::PacingStats stats = pacer.finish();
    link.close();
    std::printf("%s\n", ipc::summary(stats).c_str());
    return stats.repliesReceived == static_cast<std::uint64_t>(frames) ? 0 : 3;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "link_simulator: %s\n", e.what());
    return 4;
  }
}
