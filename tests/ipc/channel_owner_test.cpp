// who owns a channel name: a second live owner is refused naming the first's pid, a dead
// owner's name is taken over, and the queues are private to the user (mode 0600)
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <stdexcept>

#include "bondsim/ipc/channel.h"
#include "bondsim/ipc/channel_name.h"
#include "frame_pattern.h"

namespace bondsim::ipc {
namespace {

using std::chrono::milliseconds;

// a child process that owns channel `name` until the parent closes `release`
struct OwnerProcess {
  pid_t pid = -1;
  int release[2] = {-1, -1};

  explicit OwnerProcess(const std::string& name) {
    int ready[2];
    if (::pipe(ready) != 0 || ::pipe(release) != 0) throw std::runtime_error("pipe");
    pid = ::fork();
    if (pid == 0) {
      ::close(release[1]);  // else the read below never sees the parent's end close
      char c = 0;
      try {
        Channel owner = Channel::createOwner(name);
        c = 'y';
        (void)!::write(ready[1], &c, 1);
        (void)!::read(release[0], &c, 1);  // returns when the parent closes its end
      } catch (...) {
        (void)!::write(ready[1], &c, 1);
      }
      ::_exit(0);  // after the owner's destructor removed its queues
    }
    char c = 0;
    (void)!::read(ready[0], &c, 1);
    ::close(ready[0]);
    ::close(ready[1]);
    ::close(release[0]);
    if (c != 'y') throw std::runtime_error("the owner process could not create the channel");
  }
  ~OwnerProcess() { stop(); }
  void stop() {
    if (pid < 0) return;
    ::close(release[1]);
    ::waitpid(pid, nullptr, 0);
    pid = -1;
  }
};

TEST(ChannelOwner, SecondLiveOwnerIsRefusedNamingTheFirstsPid) {
  const std::string name = testing::uniqueChannelName("twice");
  OwnerProcess first(name);
  try {
    Channel::createOwner(name);
    FAIL() << "expected ChannelError";
  } catch (const ChannelError& e) {
    const std::string what = e.what();
    EXPECT_EQ(what.rfind("channel '" + name + "' is already served by pid " +
                             std::to_string(first.pid) + " (",
                         0),
              0u)
        << what;
    EXPECT_NE(what.find("; stop that viewer first or choose another channel name"),
              std::string::npos)
        << what;
  }
  // the refused attempt left the first owner's queues working
  Channel client = Channel::openClient(name, milliseconds(1000));
  EXPECT_TRUE(client.send(std::vector<std::byte>{std::byte{1}}, milliseconds(100)));
  EXPECT_FALSE(removeStaleChannel(name)) << "a live owner's queues are not stale";
  first.stop();
  Channel second = Channel::createOwner(name);  // the name is free again
  EXPECT_EQ(second.receive(milliseconds(10)), std::nullopt);
}

TEST(ChannelOwner, DeadOwnersNameIsTakenOver) {
  const std::string name = testing::uniqueChannelName("orphan");
  const pid_t pid = ::fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    Channel owner = Channel::createOwner(name);
    ::_exit(0);  // no destructor: the queues stay, owned by a dead pid
  }
  ASSERT_EQ(::waitpid(pid, nullptr, 0), pid);
  Channel owner = Channel::createOwner(name);
  Channel client = Channel::openClient(name, milliseconds(1000));
  ASSERT_TRUE(client.send(std::vector<std::byte>{std::byte{2}}, milliseconds(100)));
  EXPECT_EQ(owner.receive(milliseconds(100)), std::vector<std::byte>{std::byte{2}});
}

TEST(ChannelOwner, QueuesAreCreatedForTheUserOnlyWhateverTheUmask) {
  const std::string name = testing::uniqueChannelName("mode");
  const mode_t old = ::umask(0);
  Channel owner = Channel::createOwner(name);
  ::umask(old);
  const QueueNames queues = queueNames(name);
  for (const std::string& queue : {queues.toOwner, queues.toClient}) {
    struct stat info {};
    ASSERT_EQ(::stat(("/dev/shm/" + queue).c_str(), &info), 0) << queue;
    EXPECT_EQ(info.st_mode & 0777, 0600u) << queue;
    EXPECT_EQ(info.st_uid, ::geteuid()) << queue;
  }
}

}  // namespace
}  // namespace bondsim::ipc
