#include "bondsim/files/file_error.h"

#include <utility>

namespace bondsim::files {

FileError::FileError(std::string file, std::string message)
    : std::runtime_error(file + ": " + message),
      file_(std::move(file)),
      message_(std::move(message)) {}

}  // namespace bondsim::files
