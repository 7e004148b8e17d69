#pragma once

#include <QObject>
#include <QString>
#include <QUndoStack>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "bondsim/bondgraph/library.h"
#include "bondsim/bondgraph/model.h"
#include "document_path.h"

namespace bondsim::modeller {

/// The widget-free editing layer over one bond-graph model: it owns the model and its undo
/// stack, and every change goes through an undoable command (see model_edits.h). Documents
/// inside library references can be viewed but not edited.
class ModelDocument : public QObject {
  Q_OBJECT

 public:
  /// A document holding `model` (unmodified).
  explicit ModelDocument(bondgraph::Model model, QObject* parent = nullptr);
  /// Reads a model file; throws bondgraph::ModelError.
  static std::unique_ptr<ModelDocument> open(const QString& file);
  /// An empty model named `name`.
  static std::unique_ptr<ModelDocument> createEmpty(const std::string& name);

  /// The current model.
  const bondgraph::Model& model() const { return model_; }
  /// The undo stack; its clean state is the saved state.
  QUndoStack* undoStack() { return &undo_; }
  /// True when there are changes since the last save (or load).
  bool isModified() const { return !undo_.isClean(); }
  /// The file last read or saved ("" for a new model).
  QString filePath() const { return QString::fromStdString(model_.sourceFile); }
  /// Writes the model atomically to `file` and marks it clean; throws bondgraph::ModelError.
  void save(const QString& file);

  /// The document at `path`, or nullptr; `readOnly` tells whether it lies in a library component.
  const bondgraph::Document* document(const DocumentPath& path, bool* readOnly = nullptr) const;
  /// The component named by `path` (its last name) or nullptr.
  const bondgraph::Component* component(const DocumentPath& path) const;
  /// A component's ports: declared, fixed (placed on a side) or from its library definition.
  std::vector<bondgraph::Port> portsOf(const bondgraph::Component& component) const;
  /// The model's library (folders from its library paths).
  const bondgraph::Library& library() const;

  /// Runs `edit` on a copy of the model and pushes it as one command named `text`; when
  /// `edit` throws std::runtime_error nothing changes and its message is returned.
  std::optional<std::string> edit(const QString& text,
                                  const std::function<void(bondgraph::Model&)>& edit);
  /// The editable document at `path` inside `model`; throws std::runtime_error when there
  /// is none or it is read-only.
  static bondgraph::Document& editableDocument(bondgraph::Model& model, const DocumentPath& path);
  /// The component called `name` in `document`; throws std::runtime_error naming it if absent.
  static bondgraph::Component& editableComponent(bondgraph::Document& document,
                                                 const std::string& name);
  /// Replaces the model (used by undo and redo; the file name is kept) and emits changed().
  void replaceModel(bondgraph::Model model);

 Q_SIGNALS:
  /// The model changed (edit, undo or redo).
  void changed();

 private:
  bondgraph::Model model_;
  QUndoStack undo_;
  mutable std::unique_ptr<bondgraph::Library> library_;
};

}  // namespace bondsim::modeller
