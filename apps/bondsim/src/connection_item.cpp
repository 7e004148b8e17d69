#include "connection_item.h"

#include <QGraphicsSceneMouseEvent>
#include <QPainter>
#include <QPainterPathStroker>
#include <cmath>

#include "component_item.h"
#include "diagram_colours.h"

namespace bondsim::modeller {

ConnectionItem::ConnectionItem(ConnectionRef ref, std::vector<QPointF> points, RouteEdited onEdit)
    : ref_(ref), points_(std::move(points)), onEdit_(std::move(onEdit)) {
  setFlags(ItemIsSelectable);
  setZValue(0.5);
}

QRectF ConnectionItem::boundingRect() const {
  QPolygonF poly;
  for (const auto& p : points_) poly << p;
  return poly.boundingRect().adjusted(-12, -12, 12, 12);
}

QPainterPath ConnectionItem::shape() const {
  QPainterPath path;
  if (points_.empty()) return path;
  path.moveTo(points_.front());
  for (std::size_t i = 1; i < points_.size(); ++i) path.lineTo(points_[i]);
  QPainterPathStroker stroker;
  stroker.setWidth(8);
  return stroker.createStroke(path);
}

void ConnectionItem::paint(QPainter* painter, const QStyleOptionGraphicsItem*, QWidget*) {
  if (points_.size() < 2) return;
  painter->setRenderHint(QPainter::Antialiasing);
  const DiagramColours colours = diagramColours(*this);
  const bool powered = powerColour_.isValid() && !ref_.signal && !isSelected();
  const QColor ink = isSelected()  ? colours.selected
                     : powered     ? powerColour_
                     : ref_.signal ? colours.signal
                                   : colours.ink;
  painter->setPen(QPen(ink,
                       isSelected() ? 2.0
                       : powered    ? 4.0
                                    : 1.4,
                       ref_.signal ? Qt::DashLine : Qt::SolidLine, Qt::RoundCap));
  for (std::size_t i = 1; i < points_.size(); ++i) painter->drawLine(points_[i - 1], points_[i]);
  painter->setPen(QPen(ink, 1.6));
  const QPointF end = points_.back(), before = points_[points_.size() - 2];
  drawArrowHead(painter, end, end - before, !ref_.signal, 12);
  if (strokeEnd_ != 0 && !ref_.signal) {
    // a short bar across the bond at the end that has the effort imposed on it
    const QPointF at = strokeEnd_ < 0 ? points_.front() : points_.back();
    const QPointF next = strokeEnd_ < 0 ? points_[1] : points_[points_.size() - 2];
    const QPointF d = next - at;
    const double length = std::hypot(d.x(), d.y());
    if (length > 0) {
      const QPointF across(-d.y() / length * 7.0, d.x() / length * 7.0);
      const QPointF base = at + d / length * 1.5;
      painter->setPen(QPen(derivative_ && !isSelected() ? colours.hot : ink, 2.0));
      painter->drawLine(base - across, base + across);
    }
  }
  if (isSelected()) {
    painter->setBrush(colours.background);
    for (std::size_t i = 1; i + 1 < points_.size(); ++i)
      painter->drawRect(QRectF(points_[i] - QPointF(4, 4), QSizeF(8, 8)));
  }
}

void ConnectionItem::setCausalStroke(int end, bool derivative) {
  strokeEnd_ = end;
  derivative_ = derivative;
  update();
}

void ConnectionItem::setPowerColour(const QColor& colour) {
  powerColour_ = colour;
  update();
}

int ConnectionItem::handleAt(QPointF p) const {
  for (std::size_t i = 1; i + 1 < points_.size(); ++i)
    if (std::hypot(points_[i].x() - p.x(), points_[i].y() - p.y()) < 6) return static_cast<int>(i);
  return -1;
}

std::vector<bondgraph::Point> ConnectionItem::route() const {
  std::vector<bondgraph::Point> r;
  for (std::size_t i = 1; i + 1 < points_.size(); ++i)
    r.push_back({points_[i].x(), points_[i].y()});
  return r;
}

void ConnectionItem::mousePressEvent(QGraphicsSceneMouseEvent* event) {
  dragging_ = isSelected() ? handleAt(event->scenePos()) : -1;
  QGraphicsItem::mousePressEvent(event);
}

void ConnectionItem::mouseMoveEvent(QGraphicsSceneMouseEvent* event) {
  if (dragging_ < 0) return;
  prepareGeometryChange();
  // corners snap to the 10-unit grid
  const QPointF p = event->scenePos();
  points_[dragging_] = QPointF(std::round(p.x() / 10) * 10, std::round(p.y() / 10) * 10);
  update();
}

void ConnectionItem::mouseReleaseEvent(QGraphicsSceneMouseEvent* event) {
  const bool moved = dragging_ >= 0;
  dragging_ = -1;
  QGraphicsItem::mouseReleaseEvent(event);
  if (moved && onEdit_) onEdit_(ref_, route());
}

void ConnectionItem::mouseDoubleClickEvent(QGraphicsSceneMouseEvent* event) {
  const QPointF p = event->scenePos();
  const int h = handleAt(p);
  if (h > 0) {
    points_.erase(points_.begin() + h);
  } else {
    // insert on the nearest segment
    std::size_t best = 1;
    double bestDistance = 1e300;
    for (std::size_t i = 1; i < points_.size(); ++i) {
      const QPointF a = points_[i - 1], b = points_[i], ab = b - a;
      const double len2 = QPointF::dotProduct(ab, ab);
      const double t = len2 > 0 ? std::clamp(QPointF::dotProduct(p - a, ab) / len2, 0.0, 1.0) : 0;
      const QPointF q = a + ab * t;
      const double d = std::hypot(q.x() - p.x(), q.y() - p.y());
      if (d < bestDistance) bestDistance = d, best = i;
    }
    points_.insert(points_.begin() + static_cast<long>(best),
                   QPointF(std::round(p.x() / 10) * 10, std::round(p.y() / 10) * 10));
  }
  if (onEdit_) onEdit_(ref_, route());
}

}  // namespace bondsim::modeller
