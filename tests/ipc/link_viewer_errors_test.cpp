// the viewer link's error paths, driven in this process by a raw client channel
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <stdexcept>

#include "bondsim/ipc/binding.h"
#include "bondsim/ipc/channel.h"
#include "bondsim/ipc/codec.h"
#include "bondsim/ipc/viewer_link.h"
#include "fake_scene.h"
#include "frame_pattern.h"

namespace bondsim::ipc {
namespace {

using std::chrono::milliseconds;

constexpr milliseconds kWait{1000};

ViewerHandlers fakeHandlers(const Hello& hello, bool throwOnFrame = false) {
  return ViewerHandlers{[](const Hello& h) { return bindToScene(h, testing::fakeScene()); },
                        [hello, throwOnFrame](const Frame& f) {
                          if (throwOnFrame) throw std::runtime_error("renderer gone");
                          return testing::fakeProbes(hello, f);
                        },
                        {}};
}

Hello ownHello() {
  Hello hello = testing::baseHello();
  hello.pid = static_cast<int>(::getpid());
  return hello;
}

void post(Channel& client, const Message& message) {
  ASSERT_TRUE(client.send(encode(message), kWait));
}

Message next(Channel& client) {
  auto bytes = client.receive(kWait);
  if (!bytes) return Hello{"nothing received", 0, {}, {}, "", "", 0.0, 0.0};
  return std::get<Message>(decode(*bytes));
}

struct Fixture {
  std::string name = testing::uniqueChannelName("verr");
  ViewerLink viewer;
  Channel client;
  explicit Fixture(ViewerHandlers handlers)
      : viewer(name, std::move(handlers)), client(Channel::openClient(name, kWait)) {}

  void bind() {
    post(client, ownHello());
    ASSERT_TRUE(viewer.poll(kWait));
    ASSERT_EQ(viewer.status().state, ViewerState::Connected);
    ASSERT_TRUE(std::get<BindingReport>(next(client)).ok);
  }
};

TEST(LinkViewerErrors, GarbageIsAProtocolErrorAndTheViewerRecovers) {
  Fixture f(fakeHandlers(ownHello()));
  const std::vector<std::byte> garbage(5, std::byte{7});
  ASSERT_TRUE(f.client.send(garbage, kWait));
  EXPECT_TRUE(f.viewer.poll(kWait));
  EXPECT_EQ(f.viewer.status().state, ViewerState::Error);
  EXPECT_EQ(f.viewer.status().text,
            "protocol error from the simulator: message too short: 5 bytes, a header needs 12");
  // the bye still reaches the client through the queues it holds, though the viewer reset them
  EXPECT_EQ(next(f.client), Message(Bye{}));
  Channel fresh = Channel::openClient(f.name, kWait);
  post(fresh, ownHello());
  EXPECT_TRUE(f.viewer.poll(kWait));
  EXPECT_EQ(f.viewer.status().state, ViewerState::Connected);
  EXPECT_TRUE(std::get<BindingReport>(next(fresh)).ok);
}

TEST(LinkViewerErrors, HelloOfAnOlderProtocolIsRefusedWithAReportItCanRead) {
  Fixture f(fakeHandlers(ownHello()));
  auto hello = encode(ownHello());
  hello[4] = std::byte{1};  // a version 1 simulator's hello
  ASSERT_TRUE(f.client.send(hello, kWait));
  ASSERT_TRUE(f.viewer.poll(kWait));
  EXPECT_EQ(f.viewer.status().state, ViewerState::Error);
  EXPECT_EQ(f.viewer.status().text,
            "refused a simulator speaking protocol version 1: this viewer speaks version 2");
  // the answer is a binding report in the simulator's own version
  auto bytes = f.client.receive(kWait);
  ASSERT_TRUE(bytes.has_value());
  ASSERT_TRUE(peekHeader(*bytes).has_value());
  EXPECT_EQ(peekHeader(*bytes)->version, 1);
  (*bytes)[4] = std::byte{2};
  const auto report = std::get<BindingReport>(std::get<Message>(decode(*bytes)));
  EXPECT_FALSE(report.ok);
  ASSERT_EQ(report.errors.size(), 1u);
  EXPECT_EQ(report.errors[0],
            "the viewer speaks protocol version 2, the simulator version 1: use a simulator and "
            "viewer of the same release");
}

TEST(LinkViewerErrors, FrameWithoutTheHellosColourValueEndsTheSession) {
  Hello coloured = ownHello();
  coloured.colourName = "Pipe.err";
  coloured.colourUnits = "m";
  Fixture f(fakeHandlers(coloured));
  post(f.client, coloured);
  ASSERT_TRUE(f.viewer.poll(kWait));
  ASSERT_TRUE(std::get<BindingReport>(next(f.client)).ok);
  post(f.client, Frame{0.25, {1.0, 2.0, 3.0}, {}});
  ASSERT_TRUE(f.viewer.poll(kWait));
  EXPECT_EQ(f.viewer.status().text,
            "protocol error from the simulator: frame at t = 0.25 s has 0 colour values but the "
            "hello named 1 colour channel");
}

TEST(LinkViewerErrors, FrameWithTheWrongValueCountEndsTheSession) {
  Fixture f(fakeHandlers(ownHello()));
  f.bind();
  post(f.client, Frame{0.25, {1.0}, {}});
  EXPECT_TRUE(f.viewer.poll(kWait));
  EXPECT_EQ(f.viewer.status(),
            (ViewerStatus{ViewerState::Error, "", 0,
                          "protocol error from the simulator: frame at t = 0.25 s has 1 joint "
                          "value but the hello named 3 joints"}));
  EXPECT_EQ(next(f.client), Message(Bye{}));
}

TEST(LinkViewerErrors, FrameBeforeHelloIsAProtocolError) {
  Fixture f(fakeHandlers(ownHello()));
  post(f.client, Frame{1.5, {1.0, 2.0, 3.0}, {}});
  EXPECT_TRUE(f.viewer.poll(kWait));
  EXPECT_EQ(f.viewer.status().text,
            "protocol error from the simulator: a frame (t = 1.5 s) arrived before any hello");
}

TEST(LinkViewerErrors, FailingFrameHandlerEndsTheSessionWithItsText) {
  Fixture f(fakeHandlers(ownHello(), true));
  f.bind();
  post(f.client, Frame{0.5, {1.0, 2.0, 3.0}, {}});
  EXPECT_TRUE(f.viewer.poll(kWait));
  EXPECT_EQ(f.viewer.status().state, ViewerState::Error);
  EXPECT_EQ(f.viewer.status().text, "the viewer failed on the frame at t = 0.5 s: renderer gone");
  EXPECT_EQ(next(f.client), Message(Bye{}));
}

// the refusal of a hello that names `pid`: the report's only error, and the viewer's state
std::vector<std::string> refusalOf(int pid) {
  Fixture f(fakeHandlers(ownHello()));
  Hello hello = ownHello();
  hello.pid = pid;
  post(f.client, hello);
  EXPECT_TRUE(f.viewer.poll(kWait));
  const auto report = std::get<BindingReport>(next(f.client));
  EXPECT_FALSE(report.ok);
  EXPECT_EQ(f.viewer.status().state, ViewerState::Error);
  return report.errors;
}

TEST(LinkViewerErrors, HelloFromADeadPidIsRefused) {
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) ::_exit(0);
  ASSERT_EQ(::waitpid(child, nullptr, 0), child);
  EXPECT_EQ(refusalOf(child), std::vector<std::string>{"the hello's pid " + std::to_string(child) +
                                                       " is not a running process"});
}

TEST(LinkViewerErrors, HelloFromPidOneIsRefused) {
  EXPECT_EQ(refusalOf(1), std::vector<std::string>{"the hello's pid 1 is init, not a simulator"});
}

TEST(LinkViewerErrors, HelloFromAnotherUsersPidIsRefused) {
  if (::geteuid() != 0) GTEST_SKIP() << "needs root to start a process of another user";
  int ready[2];
  ASSERT_EQ(::pipe(ready), 0);
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    if (::setuid(65534) != 0) ::_exit(1);  // nobody
    ::close(ready[1]);                     // tells the parent the uid is changed
    ::pause();
    ::_exit(0);
  }
  ::close(ready[1]);
  char c = 0;
  (void)!::read(ready[0], &c, 1);
  ::close(ready[0]);
  EXPECT_EQ(refusalOf(child), std::vector<std::string>{"the hello's pid " + std::to_string(child) +
                                                       " belongs to another user (uid 65534)"});
  ::kill(child, SIGKILL);
  ::waitpid(child, nullptr, 0);
}

TEST(LinkViewerErrors, RepeatedHelloIsAnsweredAgain) {
  Fixture f(fakeHandlers(ownHello()));
  f.bind();
  post(f.client, ownHello());
  EXPECT_TRUE(f.viewer.poll(kWait));
  EXPECT_EQ(f.viewer.status().state, ViewerState::Connected);
  EXPECT_TRUE(std::get<BindingReport>(next(f.client)).ok);
}

TEST(LinkViewerErrors, SecondLiveSimulatorEndsTheSession) {
  Fixture f(fakeHandlers(ownHello()));
  f.bind();
  Hello other = ownHello();
  other.modelName = "intruder";
  other.pid = static_cast<int>(::getppid());
  post(f.client, other);
  EXPECT_TRUE(f.viewer.poll(kWait));
  EXPECT_EQ(f.viewer.status().state, ViewerState::Error);
  EXPECT_NE(f.viewer.status().text.find("a second simulator, model 'intruder'"), std::string::npos)
      << f.viewer.status().text;
}

TEST(LinkViewerErrors, DisconnectSaysByeAndGoesIdle) {
  Fixture f(fakeHandlers(ownHello()));
  f.bind();
  f.viewer.disconnect("the scene was closed");
  EXPECT_EQ(f.viewer.status(), (ViewerStatus{ViewerState::Idle, "", 0, "the scene was closed"}));
  EXPECT_EQ(statusLine(f.viewer.status()), "idle (the scene was closed)");
  EXPECT_EQ(next(f.client), Message(Bye{}));
}

TEST(LinkViewerErrors, HandlersAreRequired) {
  EXPECT_THROW(ViewerLink(testing::uniqueChannelName("nohandler"), ViewerHandlers{}),
               std::invalid_argument);
}

TEST(LinkViewerErrors, StatusLinesNameTheState) {
  EXPECT_EQ(statusLine({}), "idle");
  EXPECT_EQ(statusLine({ViewerState::Connected, "robotino", 42, ""}),
            "connected to model 'robotino' (pid 42)");
  EXPECT_EQ(statusLine({ViewerState::Error, "", 0, "boom"}), "error: boom");
}

}  // namespace
}  // namespace bondsim::ipc
