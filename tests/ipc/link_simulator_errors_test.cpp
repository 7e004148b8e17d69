// the simulator link's error paths against a scripted raw owner channel on a thread
#include <gtest/gtest.h>

#include <functional>
#include <thread>

#include "bondsim/ipc/channel.h"
#include "bondsim/ipc/codec.h"
#include "bondsim/ipc/simulator_link.h"
#include "fake_scene.h"
#include "frame_pattern.h"

namespace bondsim::ipc {
namespace {

using std::chrono::milliseconds;

constexpr milliseconds kWait{2000};

std::optional<Message> next(Channel& owner) {
  auto bytes = owner.receive(kWait);
  if (!bytes) return std::nullopt;
  return std::get<Message>(decode(*bytes));
}

// a viewer stand-in: owns the channel and runs `script` on its own thread
struct ScriptedViewer {
  std::string name = testing::uniqueChannelName("serr");
  Channel owner = Channel::createOwner(name);
  std::thread thread;
  explicit ScriptedViewer(std::function<void(Channel&)> script)
      : thread([this, script] { script(owner); }) {}
  ~ScriptedViewer() { thread.join(); }
};

void answerHello(Channel& owner) {
  if (auto hello = next(owner); hello && std::holds_alternative<Hello>(*hello)) {
    (void)owner.send(encode(BindingReport{true, {}, {}}), kWait);
  }
}

TEST(LinkSimulatorErrors, HelloLostInReplacedQueuesIsRetried) {
  ScriptedViewer viewer([](Channel& owner) {
    (void)next(owner);  // the first hello ...
    owner.reset();      // ... is dropped with its queues, as by a viewer just restarting
    answerHello(owner);
  });
  SimulatorLinkOptions options;
  options.helloRetry = milliseconds(60000);  // only the replaced queues can explain a retry
  SimulatorLink link = SimulatorLink::connect(viewer.name, testing::baseHello(), kWait, options);
  EXPECT_TRUE(link.bindingReport().ok);
}

TEST(LinkSimulatorErrors, UnansweredHelloIsSentAgainAfterTheRetryTime) {
  ScriptedViewer viewer([](Channel& owner) {
    (void)next(owner);  // the first hello is ignored, the queues stay
    answerHello(owner);
  });
  SimulatorLinkOptions options;
  options.helloRetry = milliseconds(200);
  SimulatorLink link = SimulatorLink::connect(viewer.name, testing::baseHello(), kWait, options);
  EXPECT_TRUE(link.bindingReport().ok);
}

TEST(LinkSimulatorErrors, ViewerOfAnOlderProtocolIsRefusedNamingBothVersions) {
  // a version 1 viewer: it cannot read our hello and answers with its own (version 1) bye
  ScriptedViewer viewer([](Channel& owner) {
    auto bytes = owner.receive(kWait);
    if (!bytes) return;
    auto bye = encode(Bye{});
    bye[4] = std::byte{1};
    (void)owner.send(bye, kWait);
  });
  try {
    (void)SimulatorLink::connect(viewer.name, testing::baseHello(), kWait);
    FAIL() << "expected LinkError";
  } catch (const LinkError& e) {
    EXPECT_EQ(std::string(e.what()), "the viewer on channel '" + viewer.name +
                                         "' sent a bad message: stale protocol version 1, this "
                                         "build speaks version 2");
  }
}

TEST(LinkSimulatorErrors, SilentViewerTimesOutWithAClearError) {
  ScriptedViewer viewer([](Channel& owner) { (void)next(owner); });
  try {
    (void)SimulatorLink::connect(viewer.name, testing::baseHello(), milliseconds(300));
    FAIL() << "expected LinkError";
  } catch (const LinkError& e) {
    EXPECT_EQ(std::string(e.what()),
              "no binding report from the viewer on channel '" + viewer.name + "' within 300 ms");
  }
}

TEST(LinkSimulatorErrors, ReplyForTheWrongTimeIsAProtocolError) {
  ScriptedViewer viewer([](Channel& owner) {
    answerHello(owner);
    (void)next(owner);  // frame at 0
    (void)owner.send(encode(Reply{1.0, {{0, 0, 0}, {0, 0, 0}}}), kWait);
    (void)next(owner);  // our bye after the protocol error
  });
  SimulatorLink link = SimulatorLink::connect(viewer.name, testing::baseHello(), kWait);
  std::string reported;
  link.setLostHandler([&](const std::string& why) { reported = why; });
  ASSERT_TRUE(link.sendFrame(0.0, testing::fakeValues(0, 3)));
  EXPECT_EQ(link.awaitReply(kWait), ReplyWait::ViewerLost);
  EXPECT_EQ(reported,
            "protocol error from the viewer: the viewer answered t = 1 s but the oldest "
            "unanswered frame is t = 0 s");
  EXPECT_EQ(link.lostReason(), reported);
  EXPECT_FALSE(link.sendFrame(0.05, testing::fakeValues(1, 3)));
  EXPECT_FALSE(link.lastReply().has_value());
}

TEST(LinkSimulatorErrors, ViewerByeMarksTheViewerLost) {
  ScriptedViewer viewer([](Channel& owner) {
    answerHello(owner);
    (void)owner.send(encode(Bye{}), kWait);
  });
  SimulatorLink link = SimulatorLink::connect(viewer.name, testing::baseHello(), kWait);
  std::this_thread::sleep_for(milliseconds(100));
  EXPECT_EQ(link.awaitReply(milliseconds(0)), ReplyWait::ViewerLost);
  EXPECT_EQ(link.lostReason(), "the viewer ended the session");
}

TEST(LinkSimulatorErrors, NothingOutstandingReturnsAtOnce) {
  ScriptedViewer viewer([](Channel& owner) {
    answerHello(owner);
    EXPECT_EQ(next(owner), Message(Bye{}));  // close() says bye
  });
  SimulatorLink link = SimulatorLink::connect(viewer.name, testing::baseHello(), kWait);
  const auto start = std::chrono::steady_clock::now();
  EXPECT_EQ(link.awaitReply(milliseconds(5000)), ReplyWait::NoneOutstanding);
  EXPECT_LT(std::chrono::steady_clock::now() - start, milliseconds(1000));
  link.close();
  link.close();  // twice is harmless
}

TEST(LinkSimulatorErrors, ReportWithAnErrorListsEveryMessage) {
  ScriptedViewer viewer([](Channel& owner) {
    (void)next(owner);
    (void)owner.send(encode(BindingReport{false, {"unknown joint 'a'", "unknown probe 'p'"}, {}}),
                     kWait);
  });
  try {
    (void)SimulatorLink::connect(viewer.name, testing::baseHello(), kWait);
    FAIL() << "expected BindingRefused";
  } catch (const BindingRefused& e) {
    EXPECT_EQ(std::string(e.what()), "the viewer on channel '" + viewer.name +
                                         "' refused model 'fake': unknown joint 'a'; unknown "
                                         "probe 'p'");
    EXPECT_EQ(e.report().errors.size(), 2u);
  }
}

}  // namespace
}  // namespace bondsim::ipc
