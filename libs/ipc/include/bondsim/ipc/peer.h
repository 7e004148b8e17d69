#pragma once

#include <chrono>
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "bondsim/ipc/channel.h"

namespace bondsim::ipc {

/// True if process `pid` exists and is not a zombie (kill(pid, 0) plus /proc state).
/// Non-positive pids are never alive.
bool processAlive(int pid);

/// Why `pid` (from a hello) cannot be a peer of this process, or nullopt if it can: it must be
/// above 1 (init is never a simulator), alive (processAlive) and run by this process's user.
std::optional<std::string> peerPidProblem(int pid);

/// How a watched receive ended.
enum class ReceiveStatus {
  Received,  ///< a message arrived
  TimedOut,  ///< the peer is alive but sent nothing in time
  PeerGone,  ///< the peer process no longer exists and left nothing in the queue
};

/// The outcome of receiveWatchingPeer().
struct WatchedReceive {
  ReceiveStatus status = ReceiveStatus::TimedOut;  ///< how the receive ended
  std::vector<std::byte> message;                  ///< the message when status is Received
};

/// Receives from `channel` for up to `timeout`, waking every `slice` to check that process
/// `peerPid` (from its hello) is still alive; returns PeerGone soon after the peer dies.
/// Throws ChannelError as Channel::receive() does (poisoned channel).
WatchedReceive receiveWatchingPeer(
    Channel& channel, int peerPid, std::chrono::milliseconds timeout,
    std::chrono::milliseconds slice = std::chrono::milliseconds(100));

}  // namespace bondsim::ipc
