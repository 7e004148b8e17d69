#pragma once

#include <string>
#include <string_view>

namespace bondsim::ipc {

/// The two queue names of a channel, one per direction.
struct QueueNames {
  std::string toOwner;   ///< simulator -> viewer: "bondsim.<uid>.<name>.to-viewer"
  std::string toClient;  ///< viewer -> simulator: "bondsim.<uid>.<name>.to-sim"
};

/// The longest channel name accepted, in characters.
inline constexpr std::size_t kMaxChannelNameLength = 64;

/// The channel name used when none is given: $BONDSIM_CHANNEL if set and valid, else "default".
std::string defaultChannelName();

/// Throws ChannelError unless `name` is 1..64 characters of [A-Za-z0-9_-].
void validateChannelName(std::string_view name);

/// The per-user base of the queue names, "bondsim.<uid>.<name>" (validates `name`).
std::string channelBaseName(std::string_view name);

/// Both queue names of channel `name` for the current user (validates `name`).
QueueNames queueNames(std::string_view name);

/// Removes both queues of channel `name` left by a crashed owner; true if any existed. Queues
/// that another live process serves are left alone (false).
bool removeStaleChannel(std::string_view name);

}  // namespace bondsim::ipc
