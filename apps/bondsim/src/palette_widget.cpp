#include "palette_widget.h"

#include <QDir>
#include <QMimeData>

#include "bondsim/bondgraph/element_kind.h"
#include "diagram_view.h"
#include "palette_entry.h"

namespace bondsim::modeller {

using bondgraph::ElementKind;

PaletteWidget::PaletteWidget(const QString& libraryFolder, QWidget* parent) : QTreeWidget(parent) {
  setHeaderHidden(true);
  setDragEnabled(true);
  setDragDropMode(DragOnly);
  setIconSize(QSize(32, 20));
  const auto group = [this](const QString& title, std::initializer_list<ElementKind> kinds) {
    auto* g = new QTreeWidgetItem(this, {title});
    g->setFlags(Qt::ItemIsEnabled);
    for (ElementKind k : kinds) {
      const QString name = QString::fromLatin1(bondgraph::kindName(k).data());
      auto* item = new QTreeWidgetItem(g, {name});
      item->setData(0, Qt::UserRole, "kind:" + name);
      item->setIcon(0, symbolIcon(k));
      item->setToolTip(
          0, kindDescription(k) + "\n" + tr("Drag onto the canvas, or double-click to place it"));
    }
    g->setExpanded(true);
  };
  group(tr("Bond-graph elements"),
        {ElementKind::SE, ElementKind::SF, ElementKind::C, ElementKind::I, ElementKind::R,
         ElementKind::TF, ElementKind::GY, ElementKind::ZeroJunction, ElementKind::OneJunction,
         ElementKind::Word});
  group(tr("Signal blocks"),
        {ElementKind::Input, ElementKind::Function, ElementKind::Integrator,
         ElementKind::Differentiator, ElementKind::Summator, ElementKind::Gain, ElementKind::Node,
         ElementKind::XTPlot, ElementKind::XYPlot, ElementKind::Ipc});
  library_ = new QTreeWidgetItem(this, {tr("Library")});
  library_->setFlags(Qt::ItemIsEnabled);
  setLibraryFolder(libraryFolder);
  connect(this, &QTreeWidget::itemDoubleClicked, this, [this](QTreeWidgetItem* item) {
    const QString key = item->data(0, Qt::UserRole).toString();
    if (!key.isEmpty()) Q_EMIT itemChosen(key);
  });
}

void PaletteWidget::setLibraryFolder(const QString& folder) {
  qDeleteAll(library_->takeChildren());
  const QDir dir(folder);
  for (const QString& file : dir.entryList({"*.bgc"}, QDir::Files, QDir::Name)) {
    const QString name = file.chopped(4);
    auto* item = new QTreeWidgetItem(library_, {name});
    item->setData(0, Qt::UserRole, "library:" + dir.absolutePath() + "|" + name);
    item->setToolTip(0, dir.absoluteFilePath(file));
  }
  library_->setExpanded(true);
}

QStringList PaletteWidget::itemKeys() const {
  QStringList keys;
  for (QTreeWidgetItemIterator it(const_cast<PaletteWidget*>(this)); *it; ++it) {
    const QString key = (*it)->data(0, Qt::UserRole).toString();
    if (!key.isEmpty()) keys << key;
  }
  return keys;
}

QMimeData* PaletteWidget::mimeData(const QList<QTreeWidgetItem*>& items) const {
  if (items.isEmpty()) return nullptr;
  const QString key = items.front()->data(0, Qt::UserRole).toString();
  if (key.isEmpty()) return nullptr;
  auto* data = new QMimeData;
  data->setData(kPaletteMimeType, key.toUtf8());
  return data;
}

}  // namespace bondsim::modeller
