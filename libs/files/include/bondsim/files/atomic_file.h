#pragma once

#include <filesystem>
#include <string_view>

namespace bondsim::files {

/// Writes `bytes` to `file` so that readers see the old content or the new, never a part: into
/// a temporary file in the target's folder, flushed to disk, then renamed over the target. A
/// symbolic link is followed and its target replaced (resolveOutputPath()); the mode of a file
/// being replaced is kept (0644 for a new one). Throws FileError naming `file`
/// and leaves no temporary behind.
void writeFileAtomically(const std::filesystem::path& file, std::string_view bytes);

}  // namespace bondsim::files
