// the channel inside one process: both directions, timeouts, sizes, roles and misuse
#include <gtest/gtest.h>

#include <thread>

#include "bondsim/ipc/channel.h"
#include "bondsim/ipc/channel_name.h"
#include "frame_pattern.h"

namespace bondsim::ipc {
namespace {

using std::chrono::milliseconds;
using Clock = std::chrono::steady_clock;

std::vector<std::byte> text(const std::string& s) {
  std::vector<std::byte> out;
  for (const char c : s) out.push_back(static_cast<std::byte>(c));
  return out;
}

TEST(Channel, CarriesMessagesBothWaysInOrder) {
  const std::string name = testing::uniqueChannelName("both");
  Channel owner = Channel::createOwner(name);
  Channel client = Channel::openClient(name, milliseconds(1000));
  EXPECT_EQ(owner.role(), ChannelRole::Owner);
  EXPECT_EQ(client.role(), ChannelRole::Client);
  EXPECT_EQ(client.name(), name);
  EXPECT_EQ(client.maxMessageBytes(), owner.maxMessageBytes());
  for (int i = 0; i < 10; ++i)
    ASSERT_TRUE(client.send(text("up" + std::to_string(i)), milliseconds(100)));
  ASSERT_TRUE(owner.send(text("down"), milliseconds(100)));
  for (int i = 0; i < 10; ++i)
    EXPECT_EQ(owner.receive(milliseconds(100)), text("up" + std::to_string(i)));
  EXPECT_EQ(client.receive(milliseconds(100)), text("down"));
  ASSERT_TRUE(owner.send({}, milliseconds(100)));
  EXPECT_EQ(client.receive(milliseconds(100)), std::vector<std::byte>{});
}

TEST(Channel, ReceiveWithNoPeerTimesOut) {
  Channel owner = Channel::createOwner(testing::uniqueChannelName("quiet"));
  const auto start = Clock::now();
  EXPECT_EQ(owner.receive(milliseconds(200)), std::nullopt);
  EXPECT_GE(Clock::now() - start, milliseconds(200));
}

TEST(Channel, SendToAFullQueueTimesOut) {
  const std::string name = testing::uniqueChannelName("full");
  Channel owner = Channel::createOwner(name, ChannelOptions{16, 2});
  ASSERT_TRUE(owner.send(text("a"), milliseconds(50)));
  ASSERT_TRUE(owner.send(text("b"), milliseconds(50)));
  const auto start = Clock::now();
  EXPECT_FALSE(owner.send(text("c"), milliseconds(100)));
  EXPECT_GE(Clock::now() - start, milliseconds(100));
}

TEST(Channel, TooBigMessageIsAClearError) {
  const std::string name = testing::uniqueChannelName("big");
  Channel owner = Channel::createOwner(name, ChannelOptions{16, 4});
  Channel client = Channel::openClient(name, milliseconds(1000));
  EXPECT_EQ(client.maxMessageBytes(), 16u);
  try {
    (void)client.send(std::vector<std::byte>(17), milliseconds(10));
    FAIL() << "expected ChannelError";
  } catch (const ChannelError& e) {
    EXPECT_EQ(std::string(e.what()),
              "channel '" + name + "': message of 17 bytes exceeds the limit of 16 bytes");
  }
  EXPECT_FALSE(client.poisoned());
  EXPECT_TRUE(client.send(std::vector<std::byte>(16), milliseconds(10)));
}

TEST(Channel, ClientWithoutOwnerFailsAfterTheTimeout) {
  const std::string name = testing::uniqueChannelName("alone");
  const auto start = Clock::now();
  try {
    Channel::openClient(name, milliseconds(150));
    FAIL() << "expected ChannelError";
  } catch (const ChannelError& e) {
    EXPECT_NE(std::string(e.what()).find("no viewer is serving channel '" + name + "'"),
              std::string::npos)
        << e.what();
  }
  EXPECT_GE(Clock::now() - start, milliseconds(150));
}

TEST(Channel, ClientWaitsForAnOwnerThatStartsLater) {
  const std::string name = testing::uniqueChannelName("late");
  std::optional<Channel> owner;
  std::thread starter([&] {
    std::this_thread::sleep_for(milliseconds(100));
    owner.emplace(Channel::createOwner(name));
  });
  Channel client = Channel::openClient(name, milliseconds(5000));
  starter.join();
  ASSERT_TRUE(client.send(text("hi"), milliseconds(100)));
  EXPECT_EQ(owner->receive(milliseconds(100)), text("hi"));
}

TEST(Channel, OwnerRemovesItsQueuesOnDestruction) {
  const std::string name = testing::uniqueChannelName("gone");
  { Channel owner = Channel::createOwner(name); }
  EXPECT_THROW(Channel::openClient(name, milliseconds(50)), ChannelError);
  EXPECT_FALSE(removeStaleChannel(name));
}

TEST(Channel, RetiringOwnerLeavesASuccessorsQueuesAlone) {
  const std::string name = testing::uniqueChannelName("succ");
  std::optional<Channel> first(Channel::createOwner(name));
  Channel second = Channel::createOwner(name);  // takes the name over
  first.reset();                                // must not remove the second owner's queues
  Channel client = Channel::openClient(name, milliseconds(200));
  ASSERT_TRUE(client.send(text("to second"), milliseconds(100)));
  EXPECT_EQ(second.receive(milliseconds(100)), text("to second"));
  // reassignment is the same situation: the new owner exists before the old one is dropped
  second = Channel::createOwner(name);
  Channel again = Channel::openClient(name, milliseconds(200));
  ASSERT_TRUE(again.send(text("to third"), milliseconds(100)));
  EXPECT_EQ(second.receive(milliseconds(100)), text("to third"));
}

TEST(Channel, ResetIsForTheOwnerAndDropsQueuedMessages) {
  const std::string name = testing::uniqueChannelName("reset");
  Channel owner = Channel::createOwner(name);
  Channel client = Channel::openClient(name, milliseconds(1000));
  ASSERT_TRUE(client.send(text("old"), milliseconds(100)));
  try {
    client.reset();
    FAIL() << "expected ChannelError";
  } catch (const ChannelError& e) {
    EXPECT_EQ(std::string(e.what()),
              "channel '" + name + "': only the owner (viewer) can reset the channel");
  }
  owner.reset();
  EXPECT_EQ(owner.receive(milliseconds(50)), std::nullopt);
  Channel fresh = Channel::openClient(name, milliseconds(1000));
  ASSERT_TRUE(fresh.send(text("new"), milliseconds(100)));
  EXPECT_EQ(owner.receive(milliseconds(100)), text("new"));
}

TEST(Channel, ConcurrentWritersLoseNothingAndKeepEachOnesOrder) {
  const std::string name = testing::uniqueChannelName("many");
  Channel owner = Channel::createOwner(name, ChannelOptions{64, 8});
  constexpr int kWriters = 3;
  constexpr int kEach = 5000;
  std::vector<std::thread> writers;
  for (int w = 0; w < kWriters; ++w) {
    writers.emplace_back([&name, w] {
      Channel client = Channel::openClient(name, milliseconds(1000));
      for (int i = 0; i < kEach; ++i) {
        if (!client.send(text(std::to_string(w) + ":" + std::to_string(i)), milliseconds(5000)))
          return;
      }
    });
  }
  std::vector<int> next(kWriters, 0);
  for (int n = 0; n < kWriters * kEach; ++n) {
    const auto message = owner.receive(milliseconds(5000));
    ASSERT_TRUE(message.has_value()) << "message " << n << " never came";
    const std::string s(reinterpret_cast<const char*>(message->data()), message->size());
    const int w = std::stoi(s.substr(0, s.find(':')));
    ASSERT_EQ(std::stoi(s.substr(s.find(':') + 1)), next[w]) << "writer " << w;
    ++next[w];
  }
  for (std::thread& t : writers) t.join();
  EXPECT_EQ(owner.receive(milliseconds(0)), std::nullopt);
}

TEST(Channel, MovedFromChannelRefusesUse) {
  Channel owner = Channel::createOwner(testing::uniqueChannelName("moved"));
  Channel other = std::move(owner);
  EXPECT_EQ(other.role(), ChannelRole::Owner);
  try {
    (void)owner.receive(milliseconds(1));  // NOLINT(bugprone-use-after-move): on purpose
    FAIL() << "expected ChannelError";
  } catch (const ChannelError& e) {
    EXPECT_STREQ(e.what(), "use of a moved-from channel");
  }
}

TEST(Channel, RejectsBadOptionsAndNames) {
  EXPECT_THROW(Channel::createOwner(testing::uniqueChannelName("opt"), ChannelOptions{0, 4}),
               ChannelError);
  try {
    Channel::createOwner(testing::uniqueChannelName("opt"), ChannelOptions{16, 0});
    FAIL() << "expected ChannelError";
  } catch (const ChannelError& e) {
    EXPECT_STREQ(e.what(), "channel capacity must be 1 to 4096 messages, got 0");
  }
  EXPECT_THROW(Channel::createOwner("bad name"), ChannelError);
  EXPECT_THROW(Channel::openClient("bad/name", milliseconds(1)), ChannelError);
}

}  // namespace
}  // namespace bondsim::ipc
