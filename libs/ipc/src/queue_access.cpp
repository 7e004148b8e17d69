#include "queue_access.h"

#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

namespace bondsim::ipc::detail {

std::unique_ptr<RingQueue> createQueue(const std::string& queue, const ChannelOptions& options) {
  return RingQueue::create(queue, options.capacity, options.maxMessageBytes);
}

std::unique_ptr<RingQueue> tryOpenQueue(const std::string& queue) {
  return RingQueue::tryOpen(queue);
}

std::uint64_t queueIdentity(const std::string& queue) {
  const int fd = ::shm_open(("/" + queue).c_str(), O_RDONLY, 0);
  if (fd < 0) return 0;
  struct stat info {};
  const bool ok = ::fstat(fd, &info) == 0;
  ::close(fd);
  return ok ? static_cast<std::uint64_t>(info.st_ino) : 0;
}

std::optional<int> queueOwner(const std::string& queue) {
  const auto opened = RingQueue::tryOpen(queue);
  if (!opened) return std::nullopt;
  return opened->ownerPid();
}

bool removeQueue(const std::string& queue) {
  return ::shm_unlink(("/" + queue).c_str()) == 0;
}

}  // namespace bondsim::ipc::detail
