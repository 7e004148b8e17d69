#include "plot_legend.h"

#include <QEvent>
#include <QPainter>
#include <QPixmap>
#include <algorithm>

#include "bondsim/ui/plot_style.h"

namespace bondsim::ui {

PlotLegend::PlotLegend(QWidget* parent) : QListWidget(parent) {
  setObjectName("legend");
  setIconSize(QSize(28, 12));
  setFrameShape(QFrame::NoFrame);
  setSelectionMode(QAbstractItemView::NoSelection);
  setToolTip(tr("Click a curve to hide or show it"));
  connect(this, &QListWidget::itemClicked, this,
          [this](QListWidgetItem* item) { Q_EMIT entryClicked(row(item)); });
}

void PlotLegend::setEntries(const QStringList& names, const std::vector<std::size_t>& pens) {
  clear();
  pens_ = pens;
  pens_.resize(static_cast<std::size_t>(names.size()), 0);
  shown_.assign(pens_.size(), true);
  int widest = 0;
  for (int i = 0; i < names.size(); ++i) {
    addItem(names[i]);
    style(i);
    widest = std::max(widest, fontMetrics().horizontalAdvance(names[i]));
  }
  columnWidth_ = std::min(widest + 60, 220);
  setBelow(below_);
}

void PlotLegend::setShown(int i, bool shown) {
  if (i < 0 || i >= count()) return;
  shown_[i] = shown;
  style(i);
}

void PlotLegend::setBelow(bool below) {
  below_ = below;
  setFlow(below ? QListView::LeftToRight : QListView::TopToBottom);
  setWrapping(below);
  setResizeMode(below ? QListView::Adjust : QListView::Fixed);
  if (below) {
    setMinimumWidth(0);
    setMaximumWidth(QWIDGETSIZE_MAX);
    const int row = fontMetrics().height() + 6;
    setFixedHeight(std::min(3, std::max(1, count())) * row + 6);
  } else {
    setMinimumHeight(0);
    setMaximumHeight(QWIDGETSIZE_MAX);
    setFixedWidth(columnWidth_);
  }
}

void PlotLegend::changeEvent(QEvent* event) {
  QListWidget::changeEvent(event);
  if (event->type() == QEvent::PaletteChange)
    for (int i = 0; i < count(); ++i) style(i);
}

void PlotLegend::style(int i) {
  QListWidgetItem* entry = item(i);
  const bool shown = shown_[i];
  const QColor grey = palette().color(QPalette::Disabled, QPalette::Text);
  QPixmap mark(28, 12);
  mark.fill(Qt::transparent);
  QPainter painter(&mark);
  painter.setRenderHint(QPainter::Antialiasing);
  QPen pen = seriesPen(pens_[i], 2.5);
  if (!shown) pen.setColor(grey);
  painter.setPen(pen);
  painter.drawLine(QPointF(1, 6), QPointF(27, 6));
  painter.end();
  entry->setIcon(QIcon(mark));
  entry->setForeground(shown ? palette().color(QPalette::Text) : grey);
  entry->setToolTip(shown ? tr("%1: click to hide").arg(entry->text())
                          : tr("%1 (hidden): click to show").arg(entry->text()));
}

}  // namespace bondsim::ui
