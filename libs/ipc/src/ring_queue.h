#pragma once

#include <chrono>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace bondsim::ipc::detail {

struct RingHeader;

/// How RingQueue::receive() ended.
enum class Take {
  Taken,     ///< a message was copied out
  TimedOut,  ///< nothing arrived before the deadline
  Stalled,   ///< a writer claimed the next slot and left it unfilled for the stall limit
  Corrupt,   ///< the next slot holds an impossible size: the segment was damaged
};

/// One direction of a channel: a bounded many-writer, many-reader message queue in a POSIX
/// shared memory segment (/dev/shm/<name>), with futex waits and no lock, so that no process
/// can leave the others waiting by dying at any point.
class RingQueue {
 public:
  /// The clock of every deadline.
  using Clock = std::chrono::steady_clock;

  /// Creates segment `name` (exclusive, mode 0600) with `capacity` slots of `slotBytes` and
  /// this process as its owner; throws ChannelError naming the queue.
  static std::unique_ptr<RingQueue> create(const std::string& name, std::size_t capacity,
                                           std::size_t slotBytes);
  /// Opens a fully made, well-formed segment `name`; nullptr if there is none (yet).
  static std::unique_ptr<RingQueue> tryOpen(const std::string& name);
  /// Unmaps the segment (it stays in /dev/shm until unlinked).
  ~RingQueue();
  RingQueue(const RingQueue&) = delete;
  RingQueue& operator=(const RingQueue&) = delete;

  /// Queues `message` (at most maxMessageBytes()); false if the queue stayed full until
  /// `deadline`.
  bool send(std::span<const std::byte> message, Clock::time_point deadline);
  /// Copies the next message into `out`; gives up at `deadline`, or with Stalled once the
  /// next slot has been claimed but not filled for `stallLimit`.
  Take receive(std::vector<std::byte>& out, Clock::time_point deadline,
               std::chrono::milliseconds stallLimit);

  /// Messages the queue holds at most.
  std::size_t capacity() const;
  /// Largest message, bytes.
  std::size_t maxMessageBytes() const;
  /// The pid of the process that created the segment.
  int ownerPid() const;

 private:
  RingQueue(void* base, std::size_t bytes);
  bool tryPut(std::span<const std::byte> message);
  Take tryTake(std::vector<std::byte>& out, std::uint64_t& unfilledAt);

  void* base_ = nullptr;
  std::size_t bytes_ = 0;
  RingHeader* header_ = nullptr;
  std::optional<std::uint64_t> stalledAt_;  // the unfilled position last seen by this reader
  Clock::time_point stalledSince_;
};

}  // namespace bondsim::ipc::detail
