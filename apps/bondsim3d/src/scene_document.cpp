#include "scene_document.h"

#include <QFileInfo>

#include "bondsim/scene/model_ids.h"
#include "bondsim/scene/schema.h"
#include "bondsim/scene/xml_writer.h"

namespace bondsim::viewer {

SceneDocument::SceneDocument(scene::Document document, QString path, QObject* parent)
    : QObject(parent), document_(std::move(document)), path_(std::move(path)) {
  connect(&undo_, &QUndoStack::indexChanged, this, &SceneDocument::treeChanged);
  // the 3D scene follows every edit (after the tree views, which listen to treeChanged)
  connect(&undo_, &QUndoStack::indexChanged, this, &SceneDocument::refreshAfterEdit);
  connect(&undo_, &QUndoStack::cleanChanged, this,
          [this](bool clean) { emit modifiedChanged(!clean); });
}

SceneDocument::~SceneDocument() {
  // commands refer to the tree: drop them first
  undo_.clear();
}

std::unique_ptr<SceneDocument> SceneDocument::createNew(ModelKind kind, const QString& name) {
  static const char* const tags[] = {"robot", "tool", "object", "project"};
  scene::Document doc;
  doc.root = std::make_unique<scene::Element>(tags[static_cast<int>(kind)]);
  doc.root->setAttribute("id", std::to_string(scene::newModelId()));
  doc.root->setAttribute("name", name.toStdString());
  doc.sourceName = name.toStdString() + ".xml";
  return std::make_unique<SceneDocument>(std::move(doc), QString());
}

QString SceneDocument::title() const {
  if (!path_.isEmpty()) return QFileInfo(path_).fileName();
  return QString::fromStdString(document_.root->attributeOr("name", "untitled")) + ".xml";
}

QString SceneDocument::xmlText() const {
  return QString::fromStdString(scene::writeString(*document_.root));
}

void SceneDocument::push(QUndoCommand* command) {
  undo_.push(command);
}

void SceneDocument::insertElement(const ElementPath& parent, std::size_t index,
                                  const scene::Element& element) {
  push(new InsertElementCommand(*document_.root, parent, index, element));
}

void SceneDocument::removeElement(const ElementPath& path) {
  push(new RemoveElementCommand(*document_.root, path));
}

QString SceneDocument::setAttribute(const ElementPath& path, const std::string& name,
                                    const std::string& value, std::size_t index) {
  scene::Element* e = elementAt(*document_.root, path);
  if (e == nullptr) return "no element at that place";
  const auto role = path.empty() ? scene::ElementRole::Root : scene::ElementRole::Nested;
  const scene::ElementSpec* spec = scene::Schema::scene().element(e->name, role);
  const scene::AttributeSpec* attr = spec != nullptr ? spec->attribute(name) : nullptr;
  if (attr == nullptr) {
    return QString("<%1> has no attribute '%2'")
        .arg(QString::fromStdString(e->name), QString::fromStdString(name));
  }
  const std::string problem = attr->validate(value);
  if (!problem.empty()) {
    return QString("%1: %2").arg(QString::fromStdString(name), QString::fromStdString(problem));
  }
  if (const std::string* old = e->attribute(name); old != nullptr && *old == value) return {};
  push(new SetAttributeCommand(*document_.root, path, name, value, index));
  return {};
}

void SceneDocument::removeAttribute(const ElementPath& path, const std::string& name) {
  push(new RemoveAttributeCommand(*document_.root, path, name));
}

bool SceneDocument::saveAs(const QString& file, QString* error) {
  try {
    scene::writeFile(*document_.root, file.toStdString());
  } catch (const std::exception& e) {
    if (error != nullptr) *error = QString::fromStdString(e.what());
    return false;
  }
  path_ = file;
  document_.sourceName = file.toStdString();
  undo_.setClean();
  return true;
}

std::unique_ptr<LiveScene> SceneDocument::resolveTree() const {
  // an unmodified file is loaded as it is on disk; an edited tree through a temporary copy
  if (!path_.isEmpty() && !isModified()) return LiveScene::fromFile(path_.toStdString());
  return LiveScene::fromTree(*document_.root, path_.isEmpty()
                                                  ? std::filesystem::path(title().toStdString())
                                                  : std::filesystem::path(path_.toStdString()));
}

void SceneDocument::createScene() {
  live_ = resolveTree();
  emit sceneRebuilt();
}

void SceneDocument::refreshScene() {
  std::unique_ptr<LiveScene> fresh = resolveTree();
  if (live_) {
    // the joints that survive the edit keep their values (by path), unless the edit changed
    // the joint's own starting value
    const scene::Kinematics& old = live_->kinematics();
    const scene::Kinematics oldStart(live_->instance());
    const scene::Kinematics& now = fresh->kinematics();
    std::map<std::string, double> kept;
    for (std::size_t i = 0; i < old.jointCount(); ++i) {
      for (std::size_t j = 0; j < now.jointCount(); ++j) {
        if (now.jointPath(j) == old.jointPath(i) && now.jointValue(j) == oldStart.jointValue(i)) {
          kept[old.jointPath(i)] = old.jointValue(i);
        }
      }
    }
    fresh->applyJointValues(kept);
  }
  live_ = std::move(fresh);
  emit sceneRefreshed();
}

void SceneDocument::refreshAfterEdit() {
  // a new model gets its first scene once it holds something
  if (!live_ && document_.root->children.empty()) return;
  try {
    refreshScene();
  } catch (const std::exception& e) {
    emit sceneError(QString::fromStdString(e.what()));
  }
}

void SceneDocument::applyJointValues(const std::map<std::string, double>& values) {
  if (!live_) return;
  live_->applyJointValues(values);
  emit jointsChanged();
}

void SceneDocument::setJointValue(std::size_t index, double value) {
  if (!live_) return;
  live_->setJointValue(index, value);
  emit jointsChanged();
}

std::vector<ProbeReading> SceneDocument::probes() const {
  return live_ ? live_->probes() : std::vector<ProbeReading>{};
}

}  // namespace bondsim::viewer
