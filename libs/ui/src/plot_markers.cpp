#include "plot_markers.h"

#include <QBrush>
#include <QChart>
#include <QGraphicsLineItem>
#include <QGraphicsSimpleTextItem>
#include <QPen>
#include <QValueAxis>
#include <algorithm>

namespace bondsim::ui {

PlotMarkers::PlotMarkers(QChart* chart, QValueAxis* x) : chart_(chart), x_(x) {}

PlotMarkers::~PlotMarkers() {
  clear();
}

void PlotMarkers::add(const PlotMarker& marker) {
  markers_.push_back(marker);
  Item item{new QGraphicsLineItem(chart_), new QGraphicsSimpleTextItem(marker.label, chart_)};
  item.line->setZValue(900);
  item.text->setZValue(901);
  style(item);
  items_.push_back(item);
  layout();
}

void PlotMarkers::clear() {
  for (Item& item : items_) {
    delete item.line;
    delete item.text;
  }
  items_.clear();
  markers_.clear();
}

void PlotMarkers::style(Item& item) const {
  QColor ink = palette_.color(QPalette::Text);
  ink.setAlpha(170);
  QPen pen(ink, 1.5, Qt::DashDotLine);
  pen.setCosmetic(true);
  item.line->setPen(pen);
  item.text->setBrush(palette_.color(QPalette::Text));
}

void PlotMarkers::applyPalette(const QPalette& palette) {
  palette_ = palette;
  for (Item& item : items_) style(item);
}

void PlotMarkers::layout() {
  const QRectF area = chart_->plotArea();
  const double span = x_->max() - x_->min();
  double lastRight = -1e300;  // labels that would overlap step down a line
  int row = 0;
  for (std::size_t i = 0; i < items_.size(); ++i) {
    const double x = markers_[i].x;
    const bool inside = span > 0.0 && x >= x_->min() && x <= x_->max() && area.width() > 0;
    items_[i].line->setVisible(inside);
    items_[i].text->setVisible(inside);
    if (!inside) continue;
    const double px = area.left() + (x - x_->min()) / span * area.width();
    items_[i].line->setLine(px, area.top(), px, area.bottom());
    const QRectF box = items_[i].text->boundingRect();
    // right of the line, or left of it near the right edge
    const double left = px + 3.0 + box.width() > area.right() ? px - 3.0 - box.width() : px + 3.0;
    row = left < lastRight ? row + 1 : 0;
    items_[i].text->setPos(left, area.top() + 2.0 + row * box.height());
    lastRight = std::max(lastRight, left + box.width());
  }
}

}  // namespace bondsim::ui
