#pragma once

#include <ostream>
#include <string>
#include <vector>

namespace bondsim::cli {

/// `bondsim-cli arrange FILE...`: lays out every document of each model (.bgm) or library
/// component (.bgc) with diagram::arrange (the modeller's Model > Arrange) and writes the file
/// back atomically; only positions and connection corner points change. Returns the exit code
/// (2 for a command-line error, 1 when a file could not be read, laid out or written).
int runArrange(const std::vector<std::string>& args, std::ostream& out, std::ostream& err);

}  // namespace bondsim::cli
