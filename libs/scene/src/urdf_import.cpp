#include "bondsim/scene/urdf_import.h"

#include <system_error>

#include "file_access.h"
#include "bondsim/scene/attribute_spec.h"
#include "bondsim/scene/document_validator.h"
#include "bondsim/scene/model_ids.h"
#include "bondsim/scene/scene_loader.h"
#include "bondsim/scene/xml_writer.h"
#include "urdf_meshes.h"
#include "urdf_model.h"
#include "urdf_source.h"
#include "urdf_tree.h"

namespace bondsim::scene {

namespace fs = std::filesystem;

UrdfImport importUrdf(const fs::path& urdfFile, const UrdfImportOptions& options) {
  const detail::UrdfSource source = detail::readUrdfSource(urdfFile);
  const std::shared_ptr<urdf::ModelInterface> model = detail::parseUrdfModel(source);
  const std::string name = options.modelName.empty() ? model->getName() : options.modelName;
  const std::string nameError =
      AttributeSpec{"name", ValueType::Name, true, {}, {}, {}}.validate(name);
  if (!nameError.empty()) {
    source.fail(source.robotLine, "<robot>: the robot's name cannot be a scene name: " + nameError +
                                      " (choose another with the file name)");
  }
  detail::UrdfMeshes meshes(source, options.packagePaths, name);
  detail::UrdfTreeCounts counts;
  UrdfImport out;
  out.document.root = detail::buildRobotTree(
      *model, source, meshes, name, options.modelId > 0 ? options.modelId : newModelId(), counts);
  out.document.sourceName = urdfFile.string();
  out.meshes = meshes.take();
  out.movingJoints = counts.movingJoints;
  out.fixedJoints = counts.fixedJoints;
  out.links = counts.links;
  // the scene's own rules (e.g. a link and a joint of one name) are checked before any file is
  // written; the messages name the URDF
  try {
    validateDocument(out.document);
  } catch (const SceneError& e) {
    source.fail(source.robotLine, "the imported robot breaks a scene rule: " + e.message());
  }
  return out;
}

void saveUrdfImport(const UrdfImport& imported, const fs::path& robotFile) {
  const std::string name = imported.document.root->attributeOr("name", "");
  if (robotFile.filename() != name + ".xml") {
    throw SceneError(robotFile.string(), 0,
                     "the robot '" + name + "' must be saved as " + name + ".xml");
  }
  const fs::path parts = modelRootOf(robotFile) / "Parts";
  std::vector<fs::path> created;
  try {
    std::error_code ec;
    if (!fs::is_directory(fs::absolute(robotFile).parent_path(), ec)) {
      throw SceneError(robotFile.string(), 0, "the folder of the robot file does not exist");
    }
    for (const ImportedMesh& m : imported.meshes) {
      const fs::path target = parts / m.part;
      fs::create_directories(target.parent_path(), ec);
      if (ec) {
        throw SceneError(target.parent_path().string(), 0,
                         "cannot create the parts folder: " + ec.message());
      }
      const bool existed = fs::exists(target);
      detail::writeFileAtomically(target, m.bytes);
      if (!existed) created.push_back(target);
    }
    writeFile(*imported.document.root, robotFile);
  } catch (...) {
    std::error_code ignored;
    for (const fs::path& f : created) fs::remove(f, ignored);
    throw;
  }
}

}  // namespace bondsim::scene
