#pragma once

#include <QTreeWidget>
#include <optional>

#include "tree_commands.h"

namespace bondsim::viewer {

/// what is selected in the tree: an element, or one attribute of it
struct TreeSelection {
  ElementPath element;  ///< the element (or the attribute's owner)
  int attribute = -1;   ///< attribute index, -1 when the element itself is selected
};

/// the Tree View tab: one node per element, one leaf per attribute ("name = value"); attribute
/// values are edited in place (the edit is reported, not applied: the owner validates it)
class TreePane : public QTreeWidget {
  Q_OBJECT

 public:
  /// an empty tree
  explicit TreePane(QWidget* parent = nullptr);
  /// replaces the shown tree by `root`'s, keeping expansion and selection where possible
  void showTree(const scene::Element& root);
  /// removes everything
  void clearTree();
  /// the current selection; nullopt when nothing is selected
  std::optional<TreeSelection> selection() const;
  /// selects the element (attribute -1) or attribute at `where`
  void select(const TreeSelection& where);
  /// the item for `where`; nullptr when not shown
  QTreeWidgetItem* itemAt(const TreeSelection& where) const;

  /// item role holding "element" or "attribute"
  static constexpr int kKindRole = Qt::UserRole + 1;
  /// item role holding the element path text (pathText)
  static constexpr int kPathRole = Qt::UserRole + 2;
  /// item role holding the attribute index (-1 for elements)
  static constexpr int kAttributeRole = Qt::UserRole + 3;
  /// item role holding the raw attribute value (what the in-place editor shows)
  static constexpr int kValueRole = Qt::UserRole + 4;

 Q_SIGNALS:
  /// the user finished editing attribute `attribute` of `element` with text `value`
  void attributeEdited(const bondsim::viewer::ElementPath& element, int attribute,
                       const QString& value);

 protected:
  /// a new palette (theme) recolours the attribute rows
  void changeEvent(QEvent* event) override;
  /// keeps Home, End, Page Up and Page Down for moving in the tree while it has the keyboard
  /// (elsewhere Home is View > Reset View)
  bool event(QEvent* event) override;

 private:
  QTreeWidgetItem* itemFor(const scene::Element& e, const ElementPath& path);
};

}  // namespace bondsim::viewer
