// a peer that dies inside a queue's critical section (the BONDSIM_IPC_TEST_HOOK hook aborts it
// between claiming a slot and filling or freeing it): no call hangs, the reader's receive throws
// after the stall limit, and the owner recovers with reset()
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>

#include "bondsim/ipc/channel.h"
#include "frame_pattern.h"

namespace bondsim::ipc {
namespace {

using std::chrono::milliseconds;
using Clock = std::chrono::steady_clock;

const std::vector<std::byte> kA{std::byte{0xA}};
const std::vector<std::byte> kB{std::byte{0xB}};

// a child opens the channel as a client, sends `before` messages normally and aborts inside
// the next send (hook "send") or inside its first receive (hook "receive")
void clientDiesInside(const std::string& name, const std::string& hook, int before) {
  const pid_t pid = ::fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    ::setenv("BONDSIM_IPC_TEST_HOOK", (hook + ":" + std::to_string(before + 1) + ":abort").c_str(),
             1);
    try {
      Channel client = Channel::openClient(name, milliseconds(1000));
      for (int i = 0; i <= before; ++i) (void)client.send(kA, milliseconds(100));
      (void)client.receive(milliseconds(1000));
    } catch (...) {
    }
    ::_exit(1);  // the hook should have aborted before this
  }
  int status = 0;
  ASSERT_EQ(::waitpid(pid, &status, 0), pid);
  ASSERT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGABRT) << "the hook did not fire";
}

TEST(PoisonedChannel, MessageLeftHalfWrittenPoisonsAfterTheStallLimit) {
  const std::string name = testing::uniqueChannelName("poison");
  Channel owner = Channel::createOwner(name);
  clientDiesInside(name, "send", 1);
  // what the writer finished before dying is delivered
  EXPECT_EQ(owner.receive(milliseconds(1000)), kA);
  const auto start = Clock::now();
  try {
    (void)owner.receive(milliseconds(5000));
    FAIL() << "expected ChannelError";
  } catch (const ChannelError& e) {
    EXPECT_EQ(std::string(e.what()),
              "channel '" + name +
                  "': receive failed (a writer left a message half written for 500 ms: it died "
                  "or stopped mid-message); the channel is poisoned until reset()");
  }
  // it gave up because of the stall limit, not the 5 s receive timeout
  EXPECT_GE(Clock::now() - start, milliseconds(500));
  EXPECT_LT(Clock::now() - start, milliseconds(5000));
  EXPECT_TRUE(owner.poisoned());
  try {
    (void)owner.send(kB, milliseconds(10));
    FAIL() << "expected ChannelError";
  } catch (const ChannelError& e) {
    EXPECT_EQ(std::string(e.what()),
              "channel '" + name + "' is poisoned by an earlier failure; call reset()");
  }
  owner.reset();
  EXPECT_FALSE(owner.poisoned());
  Channel fresh = Channel::openClient(name, milliseconds(1000));
  ASSERT_TRUE(fresh.send(kB, milliseconds(100)));
  EXPECT_EQ(owner.receive(milliseconds(100)), kB);
}

TEST(PoisonedChannel, SlotLeftTakenByADeadReaderNeverBlocksTheWriter) {
  const std::string name = testing::uniqueChannelName("taken");
  Channel owner = Channel::createOwner(name, ChannelOptions{16, 2});
  ASSERT_TRUE(owner.send(kA, milliseconds(100)));
  clientDiesInside(name, "receive", 0);  // takes kA and dies before freeing its slot
  // one slot is still free; then the queue is full for good, and send says so in time
  EXPECT_TRUE(owner.send(kB, milliseconds(100)));
  const auto start = Clock::now();
  EXPECT_FALSE(owner.send(kB, milliseconds(200)));
  EXPECT_GE(Clock::now() - start, milliseconds(200));
  owner.reset();
  Channel fresh = Channel::openClient(name, milliseconds(1000));
  ASSERT_TRUE(owner.send(kB, milliseconds(100)));
  EXPECT_EQ(fresh.receive(milliseconds(100)), kB);
}

}  // namespace
}  // namespace bondsim::ipc
