#pragma once

#include <filesystem>

namespace bondsim::files {

/// The file an output for `requested` really replaces: `requested` itself, or the end of the
/// chain of symbolic links it starts (which may not exist yet). Throws FileError naming
/// `requested` if that is a directory, a FIFO, a socket or a device, which renaming a finished
/// file over would destroy (and writing into would block or vanish).
std::filesystem::path resolveOutputPath(const std::filesystem::path& requested);

}  // namespace bondsim::files
