// a peer killed or stopped inside a queue's critical section (the BONDSIM_IPC_TEST_HOOK hook
// stops or aborts it between claiming a slot and filling or freeing it): the survivor never
// hangs, and the viewer serves the next simulator within 2 s
#include <gtest/gtest.h>

#include <map>
#include <optional>

#include "bondsim/ipc/binding.h"
#include "bondsim/ipc/channel_name.h"
#include "bondsim/ipc/pacing.h"
#include "bondsim/ipc/simulator_link.h"
#include "bondsim/ipc/viewer_link.h"
#include "fake_scene.h"
#include "frame_pattern.h"
#include "peer_process.h"

namespace bondsim::ipc {
namespace {

using Clock = std::chrono::steady_clock;
using std::chrono::milliseconds;
using testing::PeerProcess;

// generous: only a hang (the defect) gets near it
constexpr auto kGiveUp = std::chrono::seconds(20);

std::string hook(const std::string& spec) {
  return "BONDSIM_IPC_TEST_HOOK=" + spec;
}

// a viewer link in this process that remembers every status and when each pid connected
struct Viewer {
  std::vector<ViewerStatus> statuses;
  std::map<int, Clock::time_point> connectedAt;
  Hello current;
  ViewerLink link;

  explicit Viewer(const std::string& name) : link(name, handlers()) {}

  ViewerHandlers handlers() {
    ViewerHandlers h;
    h.bind = [](const Hello& hello) { return bindToScene(hello, testing::fakeScene()); };
    h.onFrame = [this](const Frame& frame) { return testing::fakeProbes(current, frame); };
    h.onStateChange = [this](const ViewerStatus& s) {
      statuses.push_back(s);
      if (s.state == ViewerState::Connected) connectedAt.emplace(s.simulatorPid, Clock::now());
    };
    return h;
  }

  // polls until `done` holds; false if it never did within kGiveUp
  template <typename Done>
  bool pollUntil(Done done) {
    const auto giveUp = Clock::now() + kGiveUp;
    while (!done()) {
      if (Clock::now() > giveUp) return false;
      if (link.poll(milliseconds(10))) current = link.hello();
    }
    return true;
  }

  std::string allTexts() const {
    std::string all;
    for (const ViewerStatus& s : statuses) all += statusLine(s) + "\n";
    return all;
  }
};

// the first simulator dies (abort) or stops (SIGSTOP) at the hooked point; then a second one
// must be served: its session connects within 2 s and completes
void simulatorCaughtInQueue(const std::string& spec, bool stops, const std::string& firstEnd) {
  const std::string name = testing::uniqueChannelName("caught");
  Viewer viewer(name);
  PeerProcess first(LINK_SIMULATOR_PATH, {name, "100000", "fast"}, {hook(spec)});
  std::optional<int> firstExit;
  bool stopped = false;
  const bool caughtInTime = viewer.pollUntil([&] {
    if (stops) return stopped = stopped || first.waitStopped(0);
    firstExit = first.wait(0);
    return *firstExit != -1;
  });
  ASSERT_TRUE(caughtInTime) << "the hooked simulator never reached the hook\n" << viewer.allTexts();
  if (!stops) {
    EXPECT_EQ(*firstExit, 128 + 6) << "expected SIGABRT from the hook";
  }

  const auto caught = Clock::now();
  PeerProcess second(LINK_SIMULATOR_PATH, {name, "20", "fast"});
  std::optional<int> secondExit;
  const bool servedInTime = viewer.pollUntil([&] {
    secondExit = second.wait(0);
    return *secondExit != -1;
  });
  ASSERT_TRUE(servedInTime) << "the viewer hung\n" << viewer.allTexts();
  EXPECT_EQ(*secondExit, 0) << viewer.allTexts();
  ASSERT_EQ(viewer.connectedAt.count(second.pid()), 1u) << viewer.allTexts();
  const double seconds =
      std::chrono::duration<double>(viewer.connectedAt[second.pid()] - caught).count();
  EXPECT_LT(seconds, 2.0) << viewer.allTexts();
  // the viewer reports the session's end after the simulator has exited: wait for the report
  const auto reported = [&] {
    const std::string all = viewer.allTexts();
    return all.find(firstEnd) != std::string::npos &&
           all.find("closed the session after 20 frames") != std::string::npos;
  };
  viewer.pollUntil(reported);
  EXPECT_NE(viewer.allTexts().find(firstEnd), std::string::npos) << viewer.allTexts();
  EXPECT_NE(viewer.allTexts().find("closed the session after 20 frames"), std::string::npos)
      << viewer.allTexts();
}

TEST(KilledInQueue, SimulatorAbortedMidSendLeavesTheViewerServing) {
  simulatorCaughtInQueue("send:2:abort", false, "ended without bye");
}

TEST(KilledInQueue, SimulatorStoppedMidSendLeavesTheViewerServing) {
  simulatorCaughtInQueue("send:2:stop", true, "a writer left a message half written for 500 ms");
}

TEST(KilledInQueue, SimulatorAbortedMidReceiveLeavesTheViewerServing) {
  simulatorCaughtInQueue("receive:2:abort", false, "ended without bye");
}

TEST(KilledInQueue, SimulatorStoppedMidReceiveLeavesTheViewerServing) {
  simulatorCaughtInQueue("receive:2:stop", true, "said hello while model 'fake'");
}

// the reverse direction: the viewer is caught; the simulator reports it lost instead of hanging
void viewerCaughtInQueue(const std::string& spec, bool stops) {
  const std::string name = testing::uniqueChannelName("vcaught");
  PeerProcess viewer(LINK_VIEWER_PATH, {name, "1"}, {hook(spec)});
  SimulatorLink link = SimulatorLink::connect(name, testing::baseHello(), std::chrono::seconds(10));
  std::string reason;
  link.setLostHandler([&](const std::string& r) { reason = r; });
  const auto giveUp = Clock::now() + kGiveUp;
  int k = 0;
  while (!link.viewerLost() && Clock::now() < giveUp) {
    if (!link.sendFrame(frameTime(k, 20.0), testing::fakeValues(k, 3))) break;
    (void)link.awaitReply(milliseconds(100));
    ++k;
  }
  ASSERT_TRUE(link.viewerLost()) << "the simulator never noticed the caught viewer";
  // a reply left half written is seen after the stall limit (500 ms); a frame never read
  // after the viewer timeout (750 ms)
  EXPECT_NE(reason.find(stops ? "no reply from the viewer for 750 ms"
                              : "a writer left a message half written for 500 ms"),
            std::string::npos)
      << reason;
  if (stops) {
    EXPECT_TRUE(viewer.waitStopped(1000));
    // a stopped viewer still owns the name: a second one is refused, naming its pid
    PeerProcess other(LINK_VIEWER_PATH, {name, "1"});
    EXPECT_EQ(other.wait(10000), 4);
    viewer.kill();
    EXPECT_EQ(viewer.wait(5000), 128 + 9);
    EXPECT_TRUE(removeStaleChannel(name));  // a killed viewer cannot remove its queues
  } else {
    EXPECT_EQ(viewer.wait(1000), 128 + 6);
    // a dead viewer's name is free: the next viewer takes it over and serves
    PeerProcess next(LINK_VIEWER_PATH, {name, "1"});
    SimulatorLink again =
        SimulatorLink::connect(name, testing::baseHello(), std::chrono::seconds(10));
    ASSERT_TRUE(again.sendFrame(0.0, testing::fakeValues(0, 3)));
    EXPECT_EQ(again.awaitReply(std::chrono::seconds(5)), ReplyWait::Received);
    again.close();
    EXPECT_EQ(next.wait(10000), 0);
  }
}

TEST(KilledInQueue, ViewerAbortedMidSendIsReportedLost) {
  viewerCaughtInQueue("send:2:abort", false);
}

TEST(KilledInQueue, ViewerStoppedMidReceiveIsReportedLost) {
  viewerCaughtInQueue("receive:2:stop", true);
}

}  // namespace
}  // namespace bondsim::ipc
