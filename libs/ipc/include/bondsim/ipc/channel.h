#pragma once

#include <chrono>
#include <cstddef>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "bondsim/ipc/channel_error.h"

namespace bondsim::ipc {

/// Which end of the channel this object is.
enum class ChannelRole {
  Owner,   ///< the viewer (server): creates the queues and removes them on destruction
  Client,  ///< the simulator: opens the owner's queues
};

/// Sizes of the two queues, chosen by the owner; a client adopts the owner's.
struct ChannelOptions {
  std::size_t maxMessageBytes = 65536;  ///< largest message, bytes (the protocol's limit)
  std::size_t capacity = 64;            ///< messages a queue holds before send() waits
};

/// A two-way message channel between two processes of the same user: one queue per direction,
/// each in POSIX shared memory (mode 0600) and free of locks, so a peer that dies or stops at any
/// point cannot make the other wait. Every call is bounded in time; a message that a peer left
/// half written makes receive() throw ChannelError after about 500 ms and marks the channel
/// poisoned. One object is used by one thread at a time.
class Channel {
 public:
  /// Viewer side: removes stale queues of `name`, then creates both queues afresh. Throws
  /// ChannelError naming the pid if another live process already serves `name`.
  static Channel createOwner(std::string_view name, const ChannelOptions& options = {});

  /// Simulator side: opens the queues of `name`, retrying until they exist or `timeout` passes
  /// (then throws ChannelError).
  static Channel openClient(std::string_view name, std::chrono::milliseconds timeout);

  /// Moves the channel; the moved-from object throws ChannelError on use.
  Channel(Channel&& other) noexcept;
  /// Moves the channel; the moved-from object throws ChannelError on use.
  Channel& operator=(Channel&& other) noexcept;
  /// Closes the channel; the owner also removes both queues.
  ~Channel();

  /// Queues one message for the peer; false if the queue stayed full for `timeout`.
  /// Throws ChannelError if the message exceeds maxMessageBytes() or the channel is poisoned.
  [[nodiscard]] bool send(std::span<const std::byte> message, std::chrono::milliseconds timeout);

  /// Takes the next message from the peer, or nullopt if none arrived within `timeout`.
  /// Throws ChannelError if the channel is poisoned.
  std::optional<std::vector<std::byte>> receive(std::chrono::milliseconds timeout);

  /// Owner only: removes and recreates both queues, dropping queued messages and clearing poison.
  /// Call it after the client died, before a new client connects. Throws ChannelError if another
  /// live process has taken the name over meanwhile.
  void reset();

  /// True once a receive found a message left half written by a dead or stopped peer.
  bool poisoned() const;
  /// Owner (viewer) or client (simulator).
  ChannelRole role() const;
  /// The channel name given at creation (not the queue names).
  const std::string& name() const;
  /// Largest message accepted by send(), bytes.
  std::size_t maxMessageBytes() const;

 private:
  struct Impl;
  explicit Channel(std::unique_ptr<Impl> impl);
  Impl& impl() const;
  std::unique_ptr<Impl> impl_;
};

}  // namespace bondsim::ipc
