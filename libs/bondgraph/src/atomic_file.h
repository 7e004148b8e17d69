// the model files' use of the one atomic writer (bondsim::files), with its errors as ModelError
#pragma once

#include <filesystem>
#include <string_view>

#include "bondsim/bondgraph/model_error.h"
#include "bondsim/files/atomic_file.h"
#include "bondsim/files/file_error.h"

namespace bondsim::bondgraph::detail {

/// replaces `file` with `content` atomically (files::writeFileAtomically); throws ModelError
/// naming the file on failure
inline void writeFileAtomically(const std::filesystem::path& file, std::string_view content) {
  try {
    files::writeFileAtomically(file, content);
  } catch (const files::FileError& e) {
    throw ModelError(e.file(), 0, "", "cannot save: " + e.message());
  }
}

}  // namespace bondsim::bondgraph::detail
