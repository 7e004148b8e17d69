#pragma once

#include <QObject>
#include <QPointer>
#include <QStringList>
#include <memory>

#include "bondsim/scene/element.h"
#include "insert_choices.h"

class QAction;
class QUndoGroup;
class QWidget;

namespace bondsim::viewer {

class SceneDocument;
class TreePane;

/// the Edit menu of the tree: insert an element or attribute (as child, above, below), edit a
/// value in place, delete, cut, copy, paste, undo and redo; every change is an undo command
/// of the active SceneDocument
class TreeEditor : public QObject {
  Q_OBJECT

 public:
  /// edits through `pane`; dialogs are parented to `dialogParent`
  TreeEditor(TreePane* pane, QWidget* dialogParent);
  ~TreeEditor() override;

  /// makes `document` the one edited (nullptr: none); it must have been added with addDocument
  void setDocument(SceneDocument* document);
  /// registers a document's undo stack
  void addDocument(SceneDocument* document);
  /// the actions for menus, context menu and shortcuts, in menu order (nullptr = separator)
  const QList<QAction*>& actions() const { return actions_; }
  /// the undo and redo actions
  QAction* undoAction() const { return undo_; }
  /// the redo action
  QAction* redoAction() const { return redo_; }

  /// the element names the insert dialog would offer at `place`
  QStringList offeredElements(InsertPlace place) const;
  /// the attribute names the insert dialog would offer at `place`
  QStringList offeredAttributes(InsertPlace place) const;
  /// inserts element `tag` at `place` (empty: asks with the insert dialog); false when nothing
  /// was inserted
  bool insertElement(InsertPlace place, const QString& tag = {});
  /// inserts attribute `name` at `place` (empty: asks); false when nothing was inserted
  bool insertAttribute(InsertPlace place, const QString& name = {});
  /// deletes the selected element or attribute; false when there is none or it may not go
  bool deleteSelection();
  /// copies the selection to the editor's clipboard (and its XML to the system clipboard)
  bool copySelection();
  /// copy, then delete
  bool cutSelection();
  /// pastes the clipboard as child of the selected element (or below it); false when the
  /// schema does not allow it there
  bool paste();
  /// starts the in-place editor on the selected attribute value
  void editValue();
  /// applies an edited attribute value, after AttributeSpec::validate; returns the problem
  QString applyValue(const ElementPath& element, int attribute, const QString& value);

 Q_SIGNALS:
  /// a user-facing message (status bar)
  void message(const QString& text);

 private:
  QString ask(const QString& title, const QStringList& names, const QStringList& descriptions);
  QAction* add(const QString& text, const QKeySequence& key, void (TreeEditor::*slot)());

  TreePane* pane_;
  QWidget* dialogParent_;
  QPointer<SceneDocument> document_;
  QUndoGroup* group_;
  QList<QAction*> actions_;
  QAction* undo_ = nullptr;
  QAction* redo_ = nullptr;
  std::unique_ptr<scene::Element> clipElement_;    // copied element, if any
  std::optional<scene::Attribute> clipAttribute_;  // copied attribute, if any
};

}  // namespace bondsim::viewer
