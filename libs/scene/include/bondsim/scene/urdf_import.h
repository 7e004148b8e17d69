// importing a URDF robot description (ROS's format) as a robot scene file and its STL parts
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "bondsim/scene/document.h"
#include "bondsim/scene/scene_error.h"

namespace bondsim::scene {

/// how importUrdf names the robot and finds its meshes
struct UrdfImportOptions {
  /// folders searched for `package://NAME/rest`, in order: DIR/NAME/rest, or DIR/rest when DIR's
  /// own name is NAME; after them, the URDF's ancestor folder named NAME
  std::vector<std::filesystem::path> packagePaths;
  /// the robot's `name` (also its file name and its folder below Parts/); "" = the URDF's robot
  /// name
  std::string modelName;
  /// the robot's `id`; 0 = a new machine-generated id (newModelId)
  long long modelId = 0;
};

/// one STL file a part of the imported robot needs, to be written below <model root>/Parts/
struct ImportedMesh {
  std::string part;              ///< path below Parts/ ("Arm/base.stl"), the part's `file`
  std::string bytes;             ///< the STL file's bytes (binary or ASCII, as read)
  std::filesystem::path source;  ///< the mesh file of the URDF it came from
};

/// a URDF turned into a robot document and the meshes its parts use
struct UrdfImport {
  Document document;                 ///< the robot tree (validated against the schema)
  std::vector<ImportedMesh> meshes;  ///< every STL file its parts name, once each
  int movingJoints = 0;              ///< revolute, continuous and prismatic joints
  int fixedJoints = 0;               ///< fixed joints (rigid frames)
  int links = 0;                     ///< links (one probe each)
};

/// reads `urdfFile` with urdfdom and maps it onto the scene format (docs/formats/urdf-import.md):
/// links become frames with a probe, joints become joints, visuals become parts or primitives.
/// Mesh paths are relative to the URDF, `file://` absolute, or `package://` through
/// `options.packagePaths`. Throws SceneError naming the URDF file, the line and the element for
/// malformed XML, an invalid URDF, a loop or a second parent in the joint graph, a non-finite
/// number, an unsupported joint type or mesh format, and a mesh that is missing or unreadable
UrdfImport importUrdf(const std::filesystem::path& urdfFile, const UrdfImportOptions& options = {});

/// writes the meshes to modelRootOf(robotFile)/Parts/ and then the robot to `robotFile`, each
/// atomically; `robotFile`'s name must be the robot's name + ".xml". On an error, the files it
/// created are removed again and SceneError is thrown
void saveUrdfImport(const UrdfImport& imported, const std::filesystem::path& robotFile);

}  // namespace bondsim::scene
