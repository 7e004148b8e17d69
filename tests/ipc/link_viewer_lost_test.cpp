// a viewer killed with SIGKILL mid-run: the simulator sees it within a second, then stops or
// goes on as its policy says
#include <gtest/gtest.h>

#include <optional>

#include "bondsim/ipc/channel_name.h"
#include "bondsim/ipc/pacing.h"
#include "bondsim/ipc/simulator_link.h"
#include "fake_scene.h"
#include "frame_pattern.h"
#include "peer_process.h"

namespace bondsim::ipc {
namespace {

using Clock = std::chrono::steady_clock;
using testing::PeerProcess;

struct LossRun {
  int calls = 0;                       // atOutput calls made
  std::optional<int> stoppedAt;        // the frame whose atOutput said Stop
  std::uint64_t framesSentAtKill = 0;  // frames out when the viewer was killed
  double secondsToReport = -1.0;       // kill -> lost handler, s
  std::string reason;                  // the lost handler's text
  std::optional<Reply> heldReply;      // lastReply() at the end
  PacingStats stats;
};

// drives `frames` outputs, kills the viewer after frame `killAt`
LossRun runAndKill(PacingMode mode, ViewerLossPolicy policy, int frames, int killAt) {
  const std::string name = testing::uniqueChannelName("vlost");
  PeerProcess viewer(LINK_VIEWER_PATH, {name, "1"});
  SimulatorLink link = SimulatorLink::connect(name, testing::baseHello(), std::chrono::seconds(5));
  LossRun run;
  Clock::time_point killedAt;
  link.setLostHandler([&](const std::string& reason) {
    run.secondsToReport = std::chrono::duration<double>(Clock::now() - killedAt).count();
    run.reason = reason;
  });
  FramePacer pacer(link, PacingOptions{20.0, mode, policy});
  for (int k = 0; k < frames; ++k) {
    ++run.calls;
    if (pacer.atOutput(frameTime(k, 20.0), testing::fakeValues(k, 3)) == PaceAction::Stop) {
      run.stoppedAt = k;
      break;
    }
    if (k == killAt) {
      run.framesSentAtKill = link.framesSent();
      killedAt = Clock::now();
      viewer.kill();
    }
  }
  run.stats = pacer.finish();
  run.heldReply = link.lastReply();
  EXPECT_EQ(viewer.wait(5000), 128 + 9);
  EXPECT_TRUE(removeStaleChannel(name));  // a killed viewer cannot remove its queues
  return run;
}

TEST(LinkViewerLost, KilledViewerStopsTheFastRunWithinASecond) {
  const LossRun run = runAndKill(PacingMode::Fast, ViewerLossPolicy::Stop, 100000, 50);
  ASSERT_TRUE(run.stoppedAt.has_value()) << "the run never stopped";
  EXPECT_LE(*run.stoppedAt, 52);
  EXPECT_GT(run.secondsToReport, 0.0);
  EXPECT_LT(run.secondsToReport, 1.5) << run.reason;
  EXPECT_TRUE(run.stats.viewerLost);
  EXPECT_EQ(run.stats.lostReason, run.reason);
  EXPECT_NE(run.reason.find("no reply from the viewer for 750 ms"), std::string::npos)
      << run.reason;
  EXPECT_EQ(run.stats.repliesReceived, 51u);  // frames 0..50 were answered before the kill
}

TEST(LinkViewerLost, KilledViewerWithContinueKeepsTheRealtimeRunGoing) {
  const LossRun run = runAndKill(PacingMode::Realtime, ViewerLossPolicy::Continue, 40, 10);
  EXPECT_FALSE(run.stoppedAt.has_value());
  EXPECT_EQ(run.calls, 40);
  EXPECT_GT(run.secondsToReport, 0.0) << "the loss was never reported";
  EXPECT_LT(run.secondsToReport, 1.5) << run.reason;
  EXPECT_TRUE(run.stats.viewerLost);
  // after the loss no frame goes out; the held reply is one the viewer gave before dying
  EXPECT_LT(run.stats.framesSent, 40u);
  EXPECT_GE(run.stats.framesSent, run.framesSentAtKill);
  ASSERT_TRUE(run.heldReply.has_value());
  EXPECT_LE(run.heldReply->frameTime, frameTime(10, 20.0));
  const int k = static_cast<int>(run.heldReply->frameTime * 20.0 + 0.5);
  EXPECT_EQ(run.heldReply->probes,
            testing::fakeProbes(testing::baseHello(),
                                Frame{frameTime(k, 20.0), testing::fakeValues(k, 3), {}}));
}

TEST(LinkViewerLost, KilledViewerWithContinueKeepsTheFastRunGoing) {
  const LossRun run = runAndKill(PacingMode::Fast, ViewerLossPolicy::Continue, 200, 20);
  EXPECT_FALSE(run.stoppedAt.has_value());
  EXPECT_EQ(run.calls, 200);
  EXPECT_LT(run.secondsToReport, 1.5) << run.reason;
  EXPECT_EQ(run.stats.repliesReceived, 21u);
  ASSERT_TRUE(run.heldReply.has_value());
  EXPECT_EQ(run.heldReply->frameTime, frameTime(20, 20.0));
}

}  // namespace
}  // namespace bondsim::ipc
