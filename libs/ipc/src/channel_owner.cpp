#include "channel_owner.h"

#include <unistd.h>

#include <chrono>
#include <fstream>
#include <string>
#include <thread>

#include "bondsim/ipc/channel_error.h"
#include "bondsim/ipc/channel_name.h"
#include "bondsim/ipc/peer.h"
#include "queue_access.h"

namespace bondsim::ipc::detail {

namespace {

// a queue that exists but is not fully made yet: give its maker a moment
constexpr std::chrono::milliseconds kMakingGrace{250};

std::optional<int> ownerOf(const std::string& queue) {
  const auto giveUp = std::chrono::steady_clock::now() + kMakingGrace;
  while (true) {
    if (auto pid = queueOwner(queue)) return pid;
    if (queueIdentity(queue) == 0) return std::nullopt;                   // no queue at all
    if (std::chrono::steady_clock::now() >= giveUp) return std::nullopt;  // left half made
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
}

std::string programOf(int pid) {
  std::ifstream comm("/proc/" + std::to_string(pid) + "/comm");
  std::string name;
  std::getline(comm, name);
  return name.empty() ? "" : " (" + name + ")";
}

}  // namespace

std::optional<int> liveOwner(std::string_view name) {
  const QueueNames queues = queueNames(name);
  for (const std::string& queue : {queues.toOwner, queues.toClient}) {
    const auto pid = ownerOf(queue);
    if (pid && *pid != static_cast<int>(::getpid()) && processAlive(*pid)) return pid;
  }
  return std::nullopt;
}

void claimChannel(std::string_view name) {
  if (const auto pid = liveOwner(name)) {
    throw ChannelError("channel '" + std::string(name) + "' is already served by pid " +
                       std::to_string(*pid) + programOf(*pid) +
                       "; stop that viewer first or choose another channel name");
  }
}

}  // namespace bondsim::ipc::detail
