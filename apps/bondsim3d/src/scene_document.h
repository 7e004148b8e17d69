#pragma once

#include <QObject>
#include <QString>
#include <QUndoStack>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "bondsim/scene/document.h"
#include "live_scene.h"
#include "tree_commands.h"

namespace bondsim::viewer {

/// the kinds of model file the File menu creates
enum class ModelKind { Robot, Tool, Object, Project };

/// one open scene file: its element tree with undoable edits, its file name and its resolved 3D
/// scene; no widgets, so the editor, the tests and a pipe session can all drive it
class SceneDocument : public QObject {
  Q_OBJECT

 public:
  /// a document for a tree read from `path` (empty for a new, unsaved model)
  SceneDocument(scene::Document document, QString path, QObject* parent = nullptr);
  ~SceneDocument() override;

  /// a new model of `kind` with a machine-generated id (scene::newModelId) and name `name`
  static std::unique_ptr<SceneDocument> createNew(ModelKind kind, const QString& name);

  /// the element tree (read only; edit through the functions below)
  const scene::Element& root() const { return *document_.root; }
  /// the file it was read from or last saved to; empty when never saved
  const QString& path() const { return path_; }
  /// the title for windows: file name, or the model name when unsaved
  QString title() const;
  /// true when there are edits not yet saved
  bool isModified() const { return !undo_.isClean(); }
  /// the undo stack holding every edit
  QUndoStack* undoStack() { return &undo_; }
  /// the XML text of the tree as it would be saved
  QString xmlText() const;

  /// inserts a copy of `element` as child `index` of `parent` (one undoable command)
  void insertElement(const ElementPath& parent, std::size_t index, const scene::Element& element);
  /// removes the element at `path` (not the root)
  void removeElement(const ElementPath& path);
  /// sets attribute `name` (inserted at `index` when new); returns the validation message
  /// (AttributeSpec::validate) and changes nothing when the value is not valid
  QString setAttribute(const ElementPath& path, const std::string& name, const std::string& value,
                       std::size_t index = static_cast<std::size_t>(-1));
  /// removes attribute `name` of the element at `path`
  void removeAttribute(const ElementPath& path, const std::string& name);

  /// writes the tree to `file` atomically (scene::writeFile) and makes it the document's path;
  /// false with the reason in `error`
  bool saveAs(const QString& file, QString* error);

  /// builds (or rebuilds) the resolved scene from the tree; throws scene::SceneError naming
  /// file and line; the previous scene stays when it throws
  void createScene();
  /// rebuilds the resolved scene from the edited tree keeping every joint value whose path
  /// still exists, and announces sceneRefreshed() (the views keep camera and trace); throws
  /// scene::SceneError naming file and line, and then the previous scene stays. Every edit,
  /// undo and redo calls it once a scene exists; a failure is announced by sceneError()
  void refreshScene();
  /// the resolved scene; nullptr before createScene()
  LiveScene* liveScene() const { return live_.get(); }
  /// sets joints by path (rad or m), updates kinematics and announces jointsChanged(); throws
  /// scene::SceneError naming an unknown path (then nothing changes)
  void applyJointValues(const std::map<std::string, double>& values);
  /// sets joint `index` (rad or m) and announces jointsChanged()
  void setJointValue(std::size_t index, double value);
  /// every probe's world position at the current joint values; empty without a scene
  std::vector<ProbeReading> probes() const;

 Q_SIGNALS:
  /// the tree changed (edit, undo or redo)
  void treeChanged();
  /// a new 3D scene was built (Create 3D Scene: views reset camera and trace)
  void sceneRebuilt();
  /// the scene was rebuilt after an edit, joint values kept (views keep camera and trace)
  void sceneRefreshed();
  /// an edit left a tree that does not resolve; `message` names file, line and element; the
  /// previous scene stays
  void sceneError(const QString& message);
  /// joint values changed: transforms and probes moved
  void jointsChanged();
  /// the modified state changed
  void modifiedChanged(bool modified);

 private:
  void push(QUndoCommand* command);
  std::unique_ptr<LiveScene> resolveTree() const;
  void refreshAfterEdit();

  scene::Document document_;
  QString path_;
  QUndoStack undo_;
  std::unique_ptr<LiveScene> live_;
};

}  // namespace bondsim::viewer
