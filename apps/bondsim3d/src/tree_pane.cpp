#include "tree_pane.h"

#include "viewer_palette.h"

#include <QEvent>
#include <QHeaderView>
#include <QKeyEvent>
#include <QLineEdit>
#include <QSet>
#include <QStyledItemDelegate>
#include <QTimer>
#include <QTreeWidgetItemIterator>

#include "bondsim/scene/element.h"

namespace bondsim::viewer {

namespace {

// edits an attribute leaf's raw value and reports it to the pane instead of writing the model
class ValueDelegate : public QStyledItemDelegate {
 public:
  explicit ValueDelegate(TreePane* pane) : QStyledItemDelegate(pane), pane_(pane) {}

  void setEditorData(QWidget* editor, const QModelIndex& index) const override {
    static_cast<QLineEdit*>(editor)->setText(index.data(TreePane::kValueRole).toString());
  }

  void setModelData(QWidget* editor, QAbstractItemModel*, const QModelIndex& index) const override {
    const QString value = static_cast<QLineEdit*>(editor)->text();
    if (value == index.data(TreePane::kValueRole).toString()) return;
    const ElementPath path =
        parsePathText(index.data(TreePane::kPathRole).toString().toStdString());
    const int attribute = index.data(TreePane::kAttributeRole).toInt();
    // the pane rebuilds on the change: let the editor close first
    TreePane* pane = pane_;
    QTimer::singleShot(0, pane, [pane, path, attribute, value] {
      emit pane->attributeEdited(path, attribute, value);
    });
  }

 private:
  TreePane* pane_;
};

// the expanded element paths below `item`
void collectExpanded(QTreeWidgetItem* item, QSet<QString>& out) {
  if (item->isExpanded()) out.insert(item->data(0, TreePane::kPathRole).toString());
  for (int i = 0; i < item->childCount(); ++i) collectExpanded(item->child(i), out);
}

void restoreExpanded(QTreeWidgetItem* item, const QSet<QString>& paths) {
  if (item->data(0, TreePane::kAttributeRole).toInt() >= 0) return;
  if (paths.contains(item->data(0, TreePane::kPathRole).toString())) item->setExpanded(true);
  for (int i = 0; i < item->childCount(); ++i) restoreExpanded(item->child(i), paths);
}

}  // namespace

TreePane::TreePane(QWidget* parent) : QTreeWidget(parent) {
  setColumnCount(1);
  setHeaderHidden(true);
  setUniformRowHeights(true);
  setSelectionMode(QAbstractItemView::SingleSelection);
  setEditTriggers(QAbstractItemView::DoubleClicked | QAbstractItemView::EditKeyPressed);
  setItemDelegate(new ValueDelegate(this));
  setContextMenuPolicy(Qt::ActionsContextMenu);
}

bool TreePane::event(QEvent* event) {
  if (event->type() == QEvent::ShortcutOverride) {
    const auto* key = static_cast<QKeyEvent*>(event);
    const bool move = key->key() == Qt::Key_Home || key->key() == Qt::Key_End ||
                      key->key() == Qt::Key_PageUp || key->key() == Qt::Key_PageDown;
    if (move && key->modifiers() == Qt::NoModifier) {
      event->accept();
      return true;
    }
  }
  return QTreeWidget::event(event);
}

void TreePane::changeEvent(QEvent* event) {
  QTreeWidget::changeEvent(event);
  if (event->type() != QEvent::PaletteChange) return;
  const QColor colour = viewerColours(palette()).attributeName;
  for (QTreeWidgetItemIterator it(this); *it != nullptr; ++it) {
    if ((*it)->data(0, kKindRole).toString() == "attribute") (*it)->setForeground(0, colour);
  }
}

QTreeWidgetItem* TreePane::itemFor(const scene::Element& e, const ElementPath& path) {
  auto* item = new QTreeWidgetItem();
  const QString pathString = QString::fromStdString(pathText(path));
  item->setText(0, QString::fromStdString(e.name));
  item->setData(0, kKindRole, QStringLiteral("element"));
  item->setData(0, kPathRole, pathString);
  item->setData(0, kAttributeRole, -1);
  item->setIcon(0, QIcon::fromTheme("folder"));
  for (size_t i = 0; i < e.attributes.size(); ++i) {
    const scene::Attribute& a = e.attributes[i];
    auto* leaf = new QTreeWidgetItem(item);
    leaf->setText(0, QString::fromStdString(a.name) + " = " + QString::fromStdString(a.value));
    leaf->setData(0, kKindRole, QStringLiteral("attribute"));
    leaf->setData(0, kPathRole, pathString);
    leaf->setData(0, kAttributeRole, static_cast<int>(i));
    leaf->setData(0, kValueRole, QString::fromStdString(a.value));
    leaf->setFlags(leaf->flags() | Qt::ItemIsEditable);
    leaf->setForeground(0, viewerColours(palette()).attributeName);
  }
  for (size_t i = 0; i < e.children.size(); ++i) {
    ElementPath childPath = path;
    childPath.push_back(i);
    item->addChild(itemFor(*e.children[i], childPath));
  }
  return item;
}

void TreePane::showTree(const scene::Element& root) {
  QSet<QString> expanded;
  const bool first = topLevelItemCount() == 0;
  if (!first) collectExpanded(topLevelItem(0), expanded);
  const auto keep = selection();
  clear();
  addTopLevelItem(itemFor(root, {}));
  if (first) {
    expandToDepth(1);
  } else {
    restoreExpanded(topLevelItem(0), expanded);
  }
  if (keep) select(*keep);
}

void TreePane::clearTree() {
  clear();
}

std::optional<TreeSelection> TreePane::selection() const {
  const QList<QTreeWidgetItem*> items = selectedItems();
  if (items.isEmpty()) return std::nullopt;
  QTreeWidgetItem* item = items.front();
  return TreeSelection{parsePathText(item->data(0, kPathRole).toString().toStdString()),
                       item->data(0, kAttributeRole).toInt()};
}

QTreeWidgetItem* TreePane::itemAt(const TreeSelection& where) const {
  QTreeWidgetItem* item = topLevelItem(0);
  if (item == nullptr) return nullptr;
  for (const std::size_t index : where.element) {
    // children come after the attribute leaves
    int attributes = 0;
    while (attributes < item->childCount() &&
           item->child(attributes)->data(0, kAttributeRole).toInt() >= 0) {
      ++attributes;
    }
    item = item->child(attributes + static_cast<int>(index));
    if (item == nullptr) return nullptr;
  }
  if (where.attribute >= 0) {
    QTreeWidgetItem* leaf = item->child(where.attribute);
    if (leaf == nullptr || leaf->data(0, kAttributeRole).toInt() != where.attribute) return nullptr;
    return leaf;
  }
  return item;
}

void TreePane::select(const TreeSelection& where) {
  QTreeWidgetItem* item = itemAt(where);
  if (item == nullptr) {
    clearSelection();
    return;
  }
  for (QTreeWidgetItem* p = item->parent(); p != nullptr; p = p->parent()) p->setExpanded(true);
  setCurrentItem(item);
  item->setSelected(true);
}

}  // namespace bondsim::viewer
