#include "bondsim/files/output_path.h"

#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <string>

#include "bondsim/files/file_error.h"

namespace bondsim::files {

namespace {

constexpr int kMaxLinks = 40;  // as the kernel's own limit on a chain of links

const char* kindOf(mode_t mode) {
  if (S_ISDIR(mode)) return "a directory";
  if (S_ISFIFO(mode)) return "a FIFO (named pipe)";
  if (S_ISSOCK(mode)) return "a socket";
  if (S_ISCHR(mode) || S_ISBLK(mode)) return "a device";
  return "not a regular file";
}

}  // namespace

std::filesystem::path resolveOutputPath(const std::filesystem::path& requested) {
  std::filesystem::path path = requested;
  for (int links = 0; links <= kMaxLinks; ++links) {
    struct stat info {};
    if (::lstat(path.c_str(), &info) != 0) {
      // a new file, or a folder that is missing or not one: the writing reports it
      if (errno == ENOENT || errno == ENOTDIR) return path;
      throw FileError(requested.string(), std::string("cannot inspect: ") + std::strerror(errno));
    }
    if (S_ISREG(info.st_mode)) return path;
    if (!S_ISLNK(info.st_mode)) {
      const std::string through =
          path == requested ? "" : " (the link leads to '" + path.string() + "')";
      throw FileError(requested.string(), std::string("refusing to write there: it is ") +
                                              kindOf(info.st_mode) + through +
                                              "; give the path of a regular file");
    }
    std::string target(static_cast<std::size_t>(info.st_size > 0 ? info.st_size : 4096), '\0');
    const ssize_t n = ::readlink(path.c_str(), target.data(), target.size());
    if (n < 0) {
      throw FileError(requested.string(),
                      std::string("cannot read the link: ") + std::strerror(errno));
    }
    target.resize(static_cast<std::size_t>(n));
    const std::filesystem::path next(target);
    path = next.is_absolute() ? next : path.parent_path() / next;
  }
  throw FileError(requested.string(), "too many levels of symbolic links");
}

}  // namespace bondsim::files
