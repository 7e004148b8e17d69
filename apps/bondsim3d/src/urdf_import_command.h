#pragma once

#include <string>
#include <vector>

#include "command_line.h"

namespace bondsim::viewer {

/// imports `urdfFile` and saves it as the robot file `robotFile` (its name is the file name
/// without .xml; the meshes go to <model root>/Parts/<name>/), resolving package:// through
/// `packagePaths`; returns a one-line summary. Throws scene::SceneError naming the file, line and
/// element, and writes nothing then
std::string importUrdfFile(const std::string& urdfFile, const std::string& robotFile,
                           const std::vector<std::string>& packagePaths);

/// --import-urdf FILE --save OUT [--package-path DIR]...: prints the summary and returns 0, or
/// prints the error on stderr and returns 1; needs no QApplication
int runImportUrdf(const CommandLine& options);

}  // namespace bondsim::viewer
