// the scene's use of bondsim::files (the one atomic writer, reads bounded in size), with its
// errors as SceneError
#pragma once

#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

#include "bondsim/files/atomic_file.h"
#include "bondsim/files/file_error.h"
#include "bondsim/files/read_limited.h"
#include "bondsim/scene/scene_error.h"

namespace bondsim::scene::detail {

/// replaces `file` with `bytes` atomically (files::writeFileAtomically); throws SceneError
/// naming the file on failure
inline void writeFileAtomically(const std::filesystem::path& file, std::string_view bytes) {
  try {
    files::writeFileAtomically(file, bytes);
  } catch (const files::FileError& e) {
    throw SceneError(e.file(), 0, e.message());
  }
}

/// the whole content of `file`, refused while reading once it passes `maxBytes`
/// (files::readFileLimited); throws SceneError naming the file, with `cannotOpen` as the
/// message when it cannot be opened
inline std::string readFileBounded(const std::filesystem::path& file, std::size_t maxBytes,
                                   const char* cannotOpen) {
  std::optional<std::string> bytes;
  try {
    bytes = files::readFileLimited(file, maxBytes);
  } catch (const files::FileError& e) {
    throw SceneError(e.file(), 0, e.message());
  }
  if (!bytes) throw SceneError(file.string(), 0, cannotOpen);
  return std::move(*bytes);
}

}  // namespace bondsim::scene::detail
