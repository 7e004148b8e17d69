// full sessions between a child fake viewer (link_viewer) and this process as the simulator
#include <gtest/gtest.h>

#include <unistd.h>

#include <cstdio>
#include <filesystem>

#include "bondsim/ipc/pacing.h"
#include "bondsim/ipc/simulator_link.h"
#include "fake_scene.h"
#include "frame_pattern.h"
#include "peer_process.h"

namespace bondsim::ipc {
namespace {

using std::chrono::milliseconds;
using testing::PeerProcess;

constexpr milliseconds kConnect{5000};

std::string logPath(const std::string& name) {
  // in this build's folder: /tmp is shared by every build and user
  const std::filesystem::path dir = std::filesystem::path(BONDSIM_BINARY_DIR) / "test-output";
  std::filesystem::create_directories(dir);
  const std::string path = (dir / (name + ".log")).string();
  std::remove(path.c_str());
  return path;
}

TEST(LinkSession, TwoHundredFastFramesAreAnsweredExactly) {
  const std::string name = testing::uniqueChannelName("session");
  const std::string log = logPath(name);
  PeerProcess viewer(LINK_VIEWER_PATH, {name, "1", log});
  const Hello hello =
      testing::fakeHello({"base/x", "base/y", "base/theta", "arm/lift"}, {"tool", "marker"});
  SimulatorLink link = SimulatorLink::connect(name, hello, kConnect);
  EXPECT_TRUE(link.bindingReport().ok);
  EXPECT_TRUE(link.bindingReport().warnings.empty());
  EXPECT_EQ(link.hello().pid, static_cast<int>(::getpid()));

  PacingOptions options;
  options.mode = PacingMode::Fast;
  FramePacer pacer(link, options);
  for (int k = 0; k < 200; ++k) {
    const double t = static_cast<double>(k) / 20.0;
    ASSERT_EQ(pacer.nextFrameTime(), t);
    const std::vector<double> values = testing::fakeValues(k, 4);
    ASSERT_EQ(pacer.atOutput(t, values), PaceAction::Continue) << link.lostReason();
    ASSERT_TRUE(link.lastReply().has_value());
    EXPECT_EQ(link.lastReply()->frameTime, t) << "frame " << k;
    // exact doubles: the viewer computed the same expressions on the values it received
    EXPECT_EQ(link.lastReply()->probes, testing::fakeProbes(link.hello(), Frame{t, values, {}}))
        << "frame " << k;
  }
  const PacingStats stats = pacer.finish();
  EXPECT_EQ(stats.framesSent, 200u);
  EXPECT_EQ(stats.repliesReceived, 200u);
  EXPECT_EQ(stats.framesSkipped, 0u);
  EXPECT_FALSE(stats.viewerLost);
  EXPECT_GT(stats.medianRoundTrip, 0.0);
  EXPECT_GE(stats.p99RoundTrip, stats.medianRoundTrip);
  link.close();
  EXPECT_EQ(viewer.wait(5000), 0);
  const std::string text = testing::readText(log);
  EXPECT_NE(text.find("connected to model 'fake' (pid " + std::to_string(::getpid()) + ")"),
            std::string::npos)
      << text;
  EXPECT_NE(text.find("closed the session after 200 frames"), std::string::npos) << text;
}

TEST(LinkSession, BackToBackSessionsNeedNoHelloRetry) {
  const std::string name = testing::uniqueChannelName("again");
  PeerProcess viewer(LINK_VIEWER_PATH, {name, "5"});
  SimulatorLinkOptions options;
  options.helloRetry = milliseconds(60000);  // a hello lost to the viewer's reset must be
                                             // noticed by the replaced queues, not by this
  for (int session = 0; session < 5; ++session) {
    SimulatorLink link = SimulatorLink::connect(name, testing::baseHello(), kConnect, options);
    for (int k = 0; k < 10; ++k) {
      ASSERT_TRUE(link.sendFrame(frameTime(k, 20.0), testing::fakeValues(k, 3)));
      ASSERT_EQ(link.awaitReply(kConnect), ReplyWait::Received) << "session " << session;
    }
    link.close();  // the next connect may open these queues before the viewer replaces them
  }
  EXPECT_EQ(viewer.wait(5000), 0);
}

TEST(LinkSession, MisnamedJointIsRefusedOnBothSides) {
  const std::string name = testing::uniqueChannelName("misnamed");
  const std::string log = logPath(name);
  PeerProcess viewer(LINK_VIEWER_PATH, {name, "1", log});
  try {
    (void)SimulatorLink::connect(name, testing::fakeHello({"base/x", "base/wheel9"}, {"tool"}),
                                 kConnect);
    FAIL() << "expected BindingRefused";
  } catch (const BindingRefused& e) {
    EXPECT_EQ(std::string(e.what()),
              "the viewer on channel '" + name +
                  "' refused model 'fake': unknown joint 'base/wheel9': the scene has no joint "
                  "with this path");
    EXPECT_FALSE(e.report().ok);
    ASSERT_EQ(e.report().errors.size(), 1u);
  }
  EXPECT_EQ(viewer.wait(5000), 0);
  EXPECT_NE(testing::readText(log).find(
                "error: refused model 'fake': unknown joint 'base/wheel9': the scene has no "
                "joint with this path"),
            std::string::npos)
      << testing::readText(log);
}

TEST(LinkSession, UnknownProbeIsRefusedWithItsName) {
  const std::string name = testing::uniqueChannelName("probe");
  PeerProcess viewer(LINK_VIEWER_PATH, {name, "1"});
  try {
    (void)SimulatorLink::connect(name, testing::fakeHello({"base/x"}, {"tool", "nozzle"}),
                                 kConnect);
    FAIL() << "expected BindingRefused";
  } catch (const BindingRefused& e) {
    EXPECT_NE(std::string(e.what()).find("unknown probe 'nozzle'"), std::string::npos) << e.what();
  }
  EXPECT_EQ(viewer.wait(5000), 0);
}

TEST(LinkSession, UndrivenSceneJointIsAWarning) {
  const std::string name = testing::uniqueChannelName("undriven");
  PeerProcess viewer(LINK_VIEWER_PATH, {name, "1"});
  SimulatorLink link = SimulatorLink::connect(name, testing::baseHello(), kConnect);
  EXPECT_TRUE(link.bindingReport().ok);
  EXPECT_TRUE(link.bindingReport().errors.empty());
  EXPECT_EQ(link.bindingReport().warnings,
            std::vector<std::string>{
                "scene joint 'arm/lift' is not driven by model 'fake'; it keeps its pose"});
  link.close();
  EXPECT_EQ(viewer.wait(5000), 0);
}

TEST(LinkSession, NoViewerIsAClearError) {
  const std::string name = testing::uniqueChannelName("absent");
  try {
    (void)SimulatorLink::connect(name, testing::baseHello(), milliseconds(200));
    FAIL() << "expected LinkError";
  } catch (const LinkError& e) {
    EXPECT_NE(std::string(e.what()).find("no viewer is serving channel '" + name + "'"),
              std::string::npos)
        << e.what();
  }
}

TEST(LinkSession, WrongValueCountIsRefusedBeforeSending) {
  const std::string name = testing::uniqueChannelName("count");
  PeerProcess viewer(LINK_VIEWER_PATH, {name, "1"});
  SimulatorLink link = SimulatorLink::connect(name, testing::baseHello(), kConnect);
  const std::vector<double> two{1.0, 2.0};
  try {
    (void)link.sendFrame(0.5, two);
    FAIL() << "expected LinkError";
  } catch (const LinkError& e) {
    EXPECT_EQ(std::string(e.what()),
              "frame at t = 0.5 s has 2 joint values but the hello named 3 joints");
  }
  EXPECT_EQ(link.framesSent(), 0u);
  link.close();
  EXPECT_THROW((void)link.sendFrame(0.5, two), LinkError);
  EXPECT_EQ(viewer.wait(5000), 0);
}

}  // namespace
}  // namespace bondsim::ipc
