// the FramePacer against a child fake viewer: realtime waits for the wall clock, fast does
// not; output times that are not frame times send nothing; frame times stepped over are skipped
#include <gtest/gtest.h>

#include <chrono>
#include <thread>

#include "bondsim/ipc/pacing.h"
#include "bondsim/ipc/simulator_link.h"
#include "fake_scene.h"
#include "frame_pattern.h"
#include "peer_process.h"

namespace bondsim::ipc {
namespace {

using Clock = std::chrono::steady_clock;
using testing::PeerProcess;

struct Session {
  std::string name = testing::uniqueChannelName("pace");
  PeerProcess viewer{LINK_VIEWER_PATH, {name, "1"}};
  SimulatorLink link = SimulatorLink::connect(name, testing::baseHello(), std::chrono::seconds(5));

  ~Session() {
    link.close();
    EXPECT_EQ(viewer.wait(5000), 0);
  }
};

TEST(PacerSession, RealtimeTwentyFramesAtTwentyFpsTakeAtLeastNineHundredFiftyMs) {
  Session s;
  FramePacer pacer(s.link, PacingOptions{20.0, PacingMode::Realtime, ViewerLossPolicy::Stop});
  std::vector<double> answered;
  const auto start = Clock::now();
  for (int k = 0; k < 20; ++k) {
    ASSERT_EQ(pacer.atOutput(frameTime(k, 20.0), testing::fakeValues(k, 3)), PaceAction::Continue);
    if (s.link.lastReply() &&
        (answered.empty() || answered.back() != s.link.lastReply()->frameTime)) {
      answered.push_back(s.link.lastReply()->frameTime);
    }
  }
  const double wall = std::chrono::duration<double>(Clock::now() - start).count();
  const PacingStats stats = pacer.finish();
  EXPECT_GE(wall, 0.95 - 0.005);  // frame 19 is due at 19/20 s; a lower bound only
  EXPECT_EQ(stats.framesSent, 20u);
  EXPECT_EQ(stats.repliesReceived, 20u);
  EXPECT_GE(stats.maxLateness, 0.0);
  // every reply seen carries an exact frame time k / 20
  ASSERT_FALSE(answered.empty());
  for (const double t : answered) {
    const auto k = static_cast<std::int64_t>(t * 20.0 + 0.5);
    EXPECT_EQ(t, static_cast<double>(k) / 20.0);
  }
  EXPECT_EQ(s.link.lastReply()->frameTime, 19.0 / 20.0);
}

// the feedback rule: on return from a frame's atOutput the reply to that very frame is held,
// in realtime as in fast, so a model holding it from t_k on lags by one frame at most
TEST(PacerSession, RealtimeHoldsTheReplyToTheFrameJustSent) {
  Session s;
  FramePacer pacer(s.link, PacingOptions{20.0, PacingMode::Realtime, ViewerLossPolicy::Stop});
  for (int k = 0; k < 10; ++k) {
    ASSERT_EQ(pacer.atOutput(frameTime(k, 20.0), testing::fakeValues(k, 3)), PaceAction::Continue);
    ASSERT_TRUE(s.link.lastReply().has_value()) << k;
    EXPECT_EQ(s.link.lastReply()->frameTime, frameTime(k, 20.0)) << k;
    EXPECT_EQ(s.link.framesInFlight(), 0u) << k;
  }
  EXPECT_EQ(pacer.finish().repliesReceived, 10u);
}

// a frame reached after its wall-clock moment is late, and counted (never in fast pacing)
TEST(PacerSession, AFrameReachedAfterItsMomentIsCountedLate) {
  Session s;
  FramePacer pacer(s.link, PacingOptions{20.0, PacingMode::Realtime, ViewerLossPolicy::Stop});
  ASSERT_EQ(pacer.atOutput(0.0, testing::fakeValues(0, 3)), PaceAction::Continue);
  // frame 1 is due 50 ms after frame 0 was reached; sleeping 200 ms reaches it later, surely
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  ASSERT_EQ(pacer.atOutput(frameTime(1, 20.0), testing::fakeValues(1, 3)), PaceAction::Continue);
  EXPECT_EQ(s.link.lastReply()->frameTime, frameTime(1, 20.0));  // late, but answered
  const PacingStats stats = pacer.finish();
  EXPECT_EQ(stats.framesLate, 1u);
  EXPECT_GE(stats.maxLateness, 0.15);
  EXPECT_NE(summary(stats).find(", 1 frame late"), std::string::npos) << summary(stats);

  Session fast;
  FramePacer lockStep(fast.link, PacingOptions{20.0, PacingMode::Fast, ViewerLossPolicy::Stop});
  ASSERT_EQ(lockStep.atOutput(0.0, testing::fakeValues(0, 3)), PaceAction::Continue);
  std::this_thread::sleep_for(std::chrono::milliseconds(100));
  ASSERT_EQ(lockStep.atOutput(frameTime(1, 20.0), testing::fakeValues(1, 3)), PaceAction::Continue);
  EXPECT_EQ(lockStep.finish().framesLate, 0u);
}

TEST(PacerSession, FinerOutputGridSendsOnlyTheFrameTimes) {
  Session s;
  FramePacer pacer(s.link, PacingOptions{20.0, PacingMode::Fast, ViewerLossPolicy::Stop});
  // the driver outputs every 0.01 s (accumulated, so slightly off): every fifth is a frame
  double t = 0.0;
  for (int i = 0; i <= 100; ++i, t += 0.01) {
    ASSERT_EQ(pacer.atOutput(t, testing::fakeValues(i, 3)), PaceAction::Continue);
    if (i % 5 == 0) {
      ASSERT_TRUE(s.link.lastReply().has_value());
      EXPECT_EQ(s.link.lastReply()->frameTime, frameTime(i / 5, 20.0));  // exact, not t
    }
  }
  const PacingStats stats = pacer.finish();
  EXPECT_EQ(stats.framesSent, 21u);
  EXPECT_EQ(stats.framesSkipped, 0u);
  EXPECT_EQ(pacer.nextFrameTime(), frameTime(21, 20.0));
}

TEST(PacerSession, SteppedOverFrameTimesAreSkipped) {
  Session s;
  FramePacer pacer(s.link, PacingOptions{20.0, PacingMode::Fast, ViewerLossPolicy::Stop});
  const std::vector<double> values = testing::fakeValues(1, 3);
  EXPECT_EQ(pacer.atOutput(0.0, values), PaceAction::Continue);
  EXPECT_EQ(pacer.atOutput(0.12, values), PaceAction::Continue);  // passes 0.05 and 0.1
  EXPECT_EQ(pacer.atOutput(0.15, values), PaceAction::Continue);
  const PacingStats stats = pacer.finish();
  EXPECT_EQ(stats.framesSent, 2u);
  EXPECT_EQ(stats.framesSkipped, 2u);
  EXPECT_EQ(s.link.lastReply()->frameTime, 0.15);
}

TEST(PacerSession, ARunStartingLateBeginsAtItsFirstFrameTime) {
  Session s;
  FramePacer pacer(s.link, PacingOptions{20.0, PacingMode::Fast, ViewerLossPolicy::Stop});
  EXPECT_EQ(pacer.atOutput(0.5, testing::fakeValues(1, 3)), PaceAction::Continue);
  EXPECT_EQ(pacer.nextFrameIndex(), 11);
  EXPECT_EQ(pacer.finish().framesSkipped, 0u);
  EXPECT_EQ(s.link.lastReply()->frameTime, 0.5);
}

TEST(PacerSession, BadFrameRateIsRejected) {
  Session s;
  EXPECT_THROW(FramePacer(s.link, PacingOptions{0.0, PacingMode::Fast, ViewerLossPolicy::Stop}),
               std::invalid_argument);
}

}  // namespace
}  // namespace bondsim::ipc
