#include "document_port_item.h"

#include <QFontMetricsF>
#include <QPainter>

#include "component_item.h"
#include "diagram_colours.h"

namespace bondsim::modeller {

namespace {

QFont labelFont() {
  QFont f;
  f.setPointSizeF(7.5);
  return f;
}

}  // namespace

DocumentPortItem::DocumentPortItem(const bondgraph::DocumentPort& port, bondgraph::Point outward)
    : port_(port), outward_(outward) {
  setPos(port.position.x, port.position.y);
  const QString text = QString::fromStdString(port.port.spec.name);
  const double w = QFontMetricsF(labelFont()).horizontalAdvance(text) + 2.0;
  label_ = QRectF(-w / 2, outward.x != 0 ? 13 : 5, w, 12);
  setFlags(ItemIsSelectable);
  setToolTip(QString::fromStdString("document port " + port.port.spec.name));
  setZValue(1);
}

QRectF DocumentPortItem::labelRect() const {
  return mapRectToScene(label_);
}

QRectF DocumentPortItem::boundingRect() const {
  return QRectF(-30, -22, 60, 44) | label_.adjusted(-1, -1, 1, 1);
}

void DocumentPortItem::paint(QPainter* painter, const QStyleOptionGraphicsItem*, QWidget*) {
  painter->setRenderHint(QPainter::Antialiasing);
  const bondgraph::Point o = outward_;
  const bool vertical = o.x != 0;
  const DiagramColours colours = diagramColours(*this);
  painter->setPen(QPen(isSelected() ? colours.selected : colours.ink, 1.3));
  painter->setBrush(colours.portFill);
  painter->drawRect(vertical ? QRectF(-4, -12, 8, 24) : QRectF(-12, -4, 24, 8));
  painter->setBrush(Qt::NoBrush);
  const QPointF in(-o.x, -o.y);
  const bool power = port_.port.spec.kind == bondgraph::PortKind::Power;
  // inside, power of an 'in' port (and an input signal) enters the document
  const bool enters = power ? port_.port.spec.direction == bondgraph::PowerDirection::In
                            : port_.port.spec.kind == bondgraph::PortKind::SignalIn;
  drawArrowHead(painter, enters ? in * 12 : QPointF(o.x, o.y) * 4, enters ? in : QPointF(o.x, o.y),
                power, 6);
  painter->setFont(labelFont());
  painter->drawText(label_, Qt::AlignCenter, QString::fromStdString(port_.port.spec.name));
}

}  // namespace bondsim::modeller
