#pragma once

#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>

namespace bondsim::files {

/// The whole content of `file`, read in chunks and refused as soon as it passes `maxBytes`, so
/// that a huge file or an endless device (/dev/zero) costs at most `maxBytes` of memory; nullopt
/// if the file cannot be opened. Throws FileError naming `file` when it is larger than
/// `maxBytes` ("the file is larger than the limit of N bytes") or a read fails.
std::optional<std::string> readFileLimited(const std::filesystem::path& file, std::size_t maxBytes);

}  // namespace bondsim::files
