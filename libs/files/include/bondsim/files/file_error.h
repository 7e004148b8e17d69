#pragma once

#include <stdexcept>
#include <string>

namespace bondsim::files {

/// A file that cannot be written: the path the user gave and what went wrong.
class FileError : public std::runtime_error {
 public:
  /// `file` as the user gave it; `message` says what failed, e.g. "it is a directory".
  FileError(std::string file, std::string message);
  /// The path as the user gave it (never a temporary or resolved name).
  const std::string& file() const { return file_; }
  /// What failed, without the path.
  const std::string& message() const { return message_; }

 private:
  std::string file_;
  std::string message_;
};

}  // namespace bondsim::files
