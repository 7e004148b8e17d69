#pragma once

#include <optional>
#include <string_view>

namespace bondsim::ipc::detail {

/// The pid of a live process other than this one that serves channel `name` (created its
/// queues), if any. Waits up to 250 ms for queues that are still being made.
std::optional<int> liveOwner(std::string_view name);

/// Throws ChannelError, naming the pid and program, if another live process serves `name`.
void claimChannel(std::string_view name);

}  // namespace bondsim::ipc::detail
