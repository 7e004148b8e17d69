#include "urdf_import_command.h"

#include <filesystem>
#include <iostream>

#include "bondsim/scene/scene_loader.h"
#include "bondsim/scene/urdf_import.h"

namespace bondsim::viewer {

std::string importUrdfFile(const std::string& urdfFile, const std::string& robotFile,
                           const std::vector<std::string>& packagePaths) {
  scene::UrdfImportOptions options;
  options.packagePaths.assign(packagePaths.begin(), packagePaths.end());
  options.modelName = std::filesystem::path(robotFile).stem().string();
  const scene::UrdfImport imported = scene::importUrdf(urdfFile, options);
  scene::saveUrdfImport(imported, robotFile);
  std::string summary = "imported " + urdfFile + ": " + std::to_string(imported.links) +
                        " links, " + std::to_string(imported.movingJoints) + " moving and " +
                        std::to_string(imported.fixedJoints) + " fixed joints, " +
                        std::to_string(imported.meshes.size()) + " meshes; wrote " + robotFile;
  if (!imported.meshes.empty()) {
    summary +=
        " and " + (scene::modelRootOf(robotFile) / "Parts" / options.modelName).string() + "/";
  }
  return summary;
}

int runImportUrdf(const CommandLine& options) {
  try {
    std::cout << importUrdfFile(options.importUrdf, options.save, options.packagePaths) << "\n";
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "bondsim3d: " << e.what() << "\n";
    return 1;
  }
}

}  // namespace bondsim::viewer
