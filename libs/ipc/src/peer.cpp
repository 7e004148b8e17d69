#include "bondsim/ipc/peer.h"

#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <fstream>
#include <sstream>
#include <string>

namespace bondsim::ipc {

namespace {

// a zombie (killed but not yet reaped) still answers kill(pid, 0); /proc tells it apart
bool isZombie(int pid) {
  std::ifstream stat("/proc/" + std::to_string(pid) + "/stat");
  if (!stat) return false;
  std::stringstream text;
  text << stat.rdbuf();
  const std::string line = text.str();
  // the state letter follows the last ')' that closes the command name
  const auto close = line.rfind(')');
  if (close == std::string::npos || close + 2 >= line.size()) return false;
  const char state = line[close + 2];
  return state == 'Z' || state == 'X';
}

}  // namespace

bool processAlive(int pid) {
  if (pid <= 0) return false;
  if (::kill(pid, 0) != 0 && errno != EPERM) return false;
  return !isZombie(pid);
}

std::optional<std::string> peerPidProblem(int pid) {
  const std::string which = "the hello's pid " + std::to_string(pid);
  if (pid == 1) return which + " is init, not a simulator";
  if (!processAlive(pid)) return which + " is not a running process";
  struct stat info {};
  if (::stat(("/proc/" + std::to_string(pid)).c_str(), &info) != 0) {
    return which + " is not a running process";
  }
  if (info.st_uid != ::geteuid()) {
    return which + " belongs to another user (uid " + std::to_string(info.st_uid) + ")";
  }
  return std::nullopt;
}

WatchedReceive receiveWatchingPeer(Channel& channel, int peerPid, std::chrono::milliseconds timeout,
                                   std::chrono::milliseconds slice) {
  using Clock = std::chrono::steady_clock;
  const auto deadline = Clock::now() + timeout;
  slice = std::max(slice, std::chrono::milliseconds(1));
  while (true) {
    const auto left =
        std::chrono::duration_cast<std::chrono::milliseconds>(deadline - Clock::now());
    const auto wait = std::clamp(left, std::chrono::milliseconds(0), slice);
    if (auto message = channel.receive(wait)) {
      return WatchedReceive{ReceiveStatus::Received, std::move(*message)};
    }
    if (!processAlive(peerPid)) {
      // the peer may have queued a last message just before dying
      if (auto last = channel.receive(std::chrono::milliseconds(0))) {
        return WatchedReceive{ReceiveStatus::Received, std::move(*last)};
      }
      return WatchedReceive{ReceiveStatus::PeerGone, {}};
    }
    if (Clock::now() >= deadline) return WatchedReceive{ReceiveStatus::TimedOut, {}};
  }
}

}  // namespace bondsim::ipc
