// the STL meshes of a URDF import: resolving mesh URIs, reading and scaling, naming the parts
#pragma once

#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include <urdf_model/link.h>

#include "bondsim/scene/urdf_import.h"
#include "urdf_source.h"

namespace bondsim::scene::detail {

/// what a part element needs of an imported mesh
struct MeshPart {
  std::string file;    ///< path below Parts/, e.g. "Arm/base.stl"
  double scale = 1.0;  ///< the part's uniform scale (1 when the mesh was scaled on import)
};

/// resolves and reads the meshes of one URDF, once per file and scale
class UrdfMeshes {
 public:
  /// meshes of `source`, named below Parts/`modelName`/, `package://` through `packagePaths`
  UrdfMeshes(const UrdfSource& source, std::vector<std::filesystem::path> packagePaths,
             std::string modelName);
  /// the part for `mesh` of link `linkName`; reads and checks the STL file (throws SceneError
  /// naming the URDF, the link's line and the mesh: unresolved, missing, not STL, unreadable)
  MeshPart part(const urdf::Mesh& mesh, const std::string& linkName);
  /// the files the parts name, in first-use order
  std::vector<ImportedMesh> take() { return std::move(files_); }

 private:
  std::filesystem::path resolve(const std::string& uri, const std::string& where) const;
  std::string freeName(const std::filesystem::path& source);

  const UrdfSource& source_;
  std::vector<std::filesystem::path> packagePaths_;
  std::string modelName_;
  std::map<std::string, MeshPart> done_;  // "scale|absolute path" -> part
  std::vector<ImportedMesh> files_;
};

}  // namespace bondsim::scene::detail
