#include "bondsim/ipc/channel_name.h"

#include <unistd.h>

#include <cstdlib>

#include "bondsim/ipc/channel_error.h"
#include "channel_owner.h"
#include "queue_access.h"

namespace bondsim::ipc {

namespace {

bool validNameChar(char c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' ||
         c == '-';
}

bool isValidName(std::string_view name) {
  if (name.empty() || name.size() > kMaxChannelNameLength) return false;
  for (const char c : name) {
    if (!validNameChar(c)) return false;
  }
  return true;
}

}  // namespace

std::string defaultChannelName() {
  const char* fromEnv = std::getenv("BONDSIM_CHANNEL");
  if (fromEnv != nullptr && isValidName(fromEnv)) return fromEnv;
  return "default";
}

void validateChannelName(std::string_view name) {
  if (!isValidName(name)) {
    throw ChannelError("invalid channel name '" + std::string(name) + "': use 1 to " +
                       std::to_string(kMaxChannelNameLength) +
                       " characters from A-Z, a-z, 0-9, '_' and '-'");
  }
}

std::string channelBaseName(std::string_view name) {
  validateChannelName(name);
  return "bondsim." + std::to_string(static_cast<unsigned long>(::getuid())) + "." +
         std::string(name);
}

QueueNames queueNames(std::string_view name) {
  const std::string base = channelBaseName(name);
  return QueueNames{base + ".to-viewer", base + ".to-sim"};
}

bool removeStaleChannel(std::string_view name) {
  const QueueNames names = queueNames(name);
  if (detail::liveOwner(name)) return false;  // not stale: another viewer serves it
  // evaluate both removals: one queue may exist without the other after a crash mid-creation
  const bool removedToOwner = detail::removeQueue(names.toOwner);
  const bool removedToClient = detail::removeQueue(names.toClient);
  return removedToOwner || removedToClient;
}

}  // namespace bondsim::ipc
