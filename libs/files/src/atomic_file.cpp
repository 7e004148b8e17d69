#include "bondsim/files/atomic_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstring>
#include <string>

#include "bondsim/files/file_error.h"
#include "bondsim/files/output_path.h"

namespace bondsim::files {

namespace {

// a temporary name next to the target, unique per process and call
std::filesystem::path temporaryName(const std::filesystem::path& target) {
  static std::atomic<unsigned> counter{0};
  const std::string name = "." + target.filename().string() + ".tmp-" + std::to_string(::getpid()) +
                           "-" + std::to_string(counter++);
  return target.parent_path() / name;
}

bool writeAll(int fd, std::string_view bytes) {
  while (!bytes.empty()) {
    const ssize_t n = ::write(fd, bytes.data(), bytes.size());
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    bytes.remove_prefix(static_cast<std::size_t>(n));
  }
  return true;
}

}  // namespace

void writeFileAtomically(const std::filesystem::path& file, std::string_view bytes) {
  const std::filesystem::path target = resolveOutputPath(file);
  const std::filesystem::path folder =
      target.parent_path().empty() ? std::filesystem::path(".") : target.parent_path();
  const std::filesystem::path temp = temporaryName(target);
  const auto fail = [&](const std::string& what, int error) {
    ::unlink(temp.c_str());
    throw FileError(file.string(), what + ": " + std::strerror(error));
  };
  mode_t mode = 0644;
  struct stat old {};
  if (::stat(target.c_str(), &old) == 0) mode = old.st_mode & 07777;
  const int fd = ::open(temp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0600);
  if (fd < 0) {
    const int error = errno;
    throw FileError(file.string(), "cannot create a temporary file in '" + folder.string() +
                                       "': " + std::strerror(error));
  }
  // every path below closes fd exactly once, whatever fails
  const bool written = writeAll(fd, bytes);
  int error = errno;
  const bool flushed = written && ::fchmod(fd, mode) == 0 && ::fsync(fd) == 0;
  if (written && !flushed) error = errno;
  const bool closed = ::close(fd) == 0;
  if (flushed && !closed) error = errno;
  if (!written) fail("cannot write", error);
  if (!flushed || !closed) fail("cannot flush to disk", error);
  if (::rename(temp.c_str(), target.c_str()) != 0) fail("cannot rename into place", errno);
  // make the rename itself durable
  const int dir = ::open(folder.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (dir >= 0) {
    ::fsync(dir);
    ::close(dir);
  }
}

}  // namespace bondsim::files
