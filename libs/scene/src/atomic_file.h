// the scene's use of the one atomic writer (bondsim::files), with its errors as SceneError
#pragma once

#include <filesystem>
#include <string_view>

#include "bondsim/files/atomic_file.h"
#include "bondsim/files/file_error.h"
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

}  // namespace bondsim::scene::detail
