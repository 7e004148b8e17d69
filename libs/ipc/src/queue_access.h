#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>

#include "bondsim/ipc/channel.h"
#include "ring_queue.h"

namespace bondsim::ipc::detail {

/// Creates queue `queue` (exclusive, mode 0600, this process as owner); throws ChannelError
/// naming the queue.
std::unique_ptr<RingQueue> createQueue(const std::string& queue, const ChannelOptions& options);

/// Opens an existing, fully made queue; nullptr while the owner has not made it yet.
std::unique_ptr<RingQueue> tryOpenQueue(const std::string& queue);

/// An identity of the queue's current shared memory object (its inode), 0 if there is none;
/// it changes when the queue is removed and created again.
std::uint64_t queueIdentity(const std::string& queue);

/// The pid of the process that made queue `queue`, if the queue exists and is fully made.
std::optional<int> queueOwner(const std::string& queue);

/// Removes queue `queue` from /dev/shm; true if it existed. Mappings stay valid until unmapped.
bool removeQueue(const std::string& queue);

}  // namespace bondsim::ipc::detail
