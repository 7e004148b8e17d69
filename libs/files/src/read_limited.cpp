#include "bondsim/files/read_limited.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "bondsim/files/file_error.h"

namespace bondsim::files {

std::optional<std::string> readFileLimited(const std::filesystem::path& file,
                                           std::size_t maxBytes) {
  const int fd = ::open(file.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) return std::nullopt;
  std::string content;
  char chunk[65536];
  while (true) {
    const ssize_t n = ::read(fd, chunk, sizeof chunk);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) {
      const int error = errno;
      ::close(fd);
      throw FileError(file.string(), std::string("read error: ") + std::strerror(error));
    }
    if (n == 0) break;
    if (content.size() + static_cast<std::size_t>(n) > maxBytes) {
      ::close(fd);
      throw FileError(file.string(), "the file is larger than the limit of " +
                                         std::to_string(maxBytes) + " bytes");
    }
    content.append(chunk, static_cast<std::size_t>(n));
  }
  ::close(fd);
  return content;
}

}  // namespace bondsim::files
