#include "component_item.h"

#include <QFontMetricsF>
#include <QPainter>
#include <QStyleOptionGraphicsItem>
#include <cmath>

#include "diagram_colours.h"

namespace bondsim::modeller {

using bondgraph::ElementKind;
using bondgraph::PortKind;

namespace {

QPointF toQt(bondgraph::Point p) {
  return {p.x, p.y};
}

QRectF toQt(const diagram::Rect& r) {
  return {r.left, r.top, r.right - r.left, r.bottom - r.top};
}

QFont labelFont(double points) {
  QFont font;
  font.setPointSizeF(points);
  return font;
}

double textWidth(const QString& text, double points) {
  return QFontMetricsF(labelFont(points)).horizontalAdvance(text) + 2.0;
}

QString symbolText(const bondgraph::Component& c) {
  switch (c.kind) {
    case ElementKind::ZeroJunction:
      return "0";
    case ElementKind::OneJunction:
      return "1";
    case ElementKind::Integrator:
      return QString::fromUtf8("\u222b");
    case ElementKind::Differentiator:
      return "d/dt";
    case ElementKind::Summator:
      return QString::fromUtf8("\u03a3");
    case ElementKind::Node:
      return QString::fromUtf8("\u2022");
    case ElementKind::XTPlot:
      return "x-t";
    case ElementKind::XYPlot:
      return "x-y";
    case ElementKind::Word:
      return QString::fromStdString(c.name);
    case ElementKind::Function:
      return "f(u)";
    default:
      return QString::fromLatin1(bondgraph::kindName(c.kind).data());
  }
}

}  // namespace

void drawArrowHead(QPainter* painter, QPointF tip, QPointF dir, bool half, double length) {
  const double n = std::hypot(dir.x(), dir.y());
  if (n < 1e-9) return;
  const QPointF d(dir.x() / n, dir.y() / n), side(-d.y(), d.x());
  const QPointF back = tip - d * length;
  if (half) {
    painter->drawLine(tip, back + side * (length * 0.6));
  } else {
    const QPolygonF head({tip, back + side * (length * 0.45), back - side * (length * 0.45)});
    painter->save();
    painter->setBrush(painter->pen().color());
    painter->drawPolygon(head);
    painter->restore();
  }
}

ComponentItem::ComponentItem(const bondgraph::Component& component,
                             std::vector<bondgraph::Port> ports)
    : name_(component.name),
      ports_(diagram::drawnPorts(component.kind, std::move(ports))),
      size_(symbolSize(component, ports_)),
      placed_(toQt(component.placement.position)) {
  copy_.name = component.name;
  copy_.kind = component.kind;
  copy_.reference = component.reference;
  // the item draws around its own origin; placement keeps rotation and flip
  copy_.placement = component.placement;
  copy_.placement.position = {0, 0};
  setPos(placed_);
  setFlags(ItemIsSelectable | ItemIsMovable | ItemSendsGeometryChanges);
  setToolTip(QString::fromStdString(
      component.name + " (" + std::string(bondgraph::kindName(component.kind)) +
      (component.reference.empty() ? "" : ", " + component.reference) + ")"));
  setZValue(1);
  if (diagram::hasNameLabel(copy_)) {
    const QString text = QString::fromStdString(name_);
    labels_.push_back(
        {toQt(diagram::nameLabelBox(copy_, size_, textWidth(text, diagram::kNameLabelPoints))),
         text, diagram::kNameLabelPoints, ""});
  }
  for (const auto& p : ports_) {
    const QString text = QString::fromStdString(p.spec.name);
    const QRectF box = toQt(diagram::portLabelBox(portAnchor(copy_, p, size_),
                                                  textWidth(text, diagram::kPortLabelPoints)));
    labels_.push_back({box, text, diagram::kPortLabelPoints, p.spec.name});
  }
}

QRectF ComponentItem::bodyRect() const {
  return mapRectToScene(toQt(diagram::bodyBox(copy_, size_)));
}

std::vector<QRectF> ComponentItem::labelRects() const {
  std::vector<QRectF> rects;
  for (const auto& l : labels_)
    if (l.port.empty() || diagram::hasPortLabels(copy_)) rects.push_back(mapRectToScene(l.box));
  return rects;
}

QRectF ComponentItem::boundingRect() const {
  const double r = std::max(size_.width, size_.height) / 2 + 14;
  QRectF box(-r, -r - 14, 2 * r, 2 * r + 28);
  for (const auto& l : labels_) box |= l.box.adjusted(-1, -1, 1, 1);
  return box;
}

std::optional<std::string> ComponentItem::portAt(QPointF scenePos, double radius) const {
  for (const auto& p : ports_) {
    const QPointF a = mapToScene(toQt(portAnchor(copy_, p, size_).position));
    if (std::hypot(a.x() - scenePos.x(), a.y() - scenePos.y()) <= radius) return p.spec.name;
  }
  return std::nullopt;
}

QPointF ComponentItem::portPosition(const std::string& port) const {
  for (const auto& p : ports_)
    if (p.spec.name == port) return mapToScene(toQt(portAnchor(copy_, p, size_).position));
  return scenePos();
}

QPointF ComponentItem::portOutward(const std::string& port) const {
  for (const auto& p : ports_)
    if (p.spec.name == port) return toQt(portAnchor(copy_, p, size_).outward);
  return {1, 0};
}

void ComponentItem::highlightPort(const std::string& port) {
  highlighted_ = port;
  update();
}

void ComponentItem::paint(QPainter* painter, const QStyleOptionGraphicsItem*, QWidget*) {
  const bool selected = isSelected();
  const DiagramColours colours = diagramColours(*this);
  const QColor ink = selected ? colours.selected : colours.ink;
  painter->setPen(QPen(ink, selected ? 2.0 : 1.3));
  painter->setRenderHint(QPainter::Antialiasing);
  const double w = size_.width, h = size_.height;
  // the body, turned and mirrored like the placement
  QPolygonF body;
  for (auto [x, y] : {std::pair{-w / 2, -h / 2}, {w / 2, -h / 2}, {w / 2, h / 2}, {-w / 2, h / 2}})
    body << toQt(applyPlacement(copy_.placement, {x, y}));
  const bool boxed = copy_.kind == ElementKind::Word || bondgraph::isSignalBlock(copy_.kind);
  QFont font = painter->font();
  if (boxed) {
    painter->setBrush(copy_.kind == ElementKind::Word ? colours.wordFill : colours.blockFill);
    painter->drawPolygon(body);
    painter->setBrush(Qt::NoBrush);
  } else if (selected) {
    painter->setPen(QPen(ink, 1.0, Qt::DashLine));
    painter->drawPolygon(body);
    painter->setPen(QPen(ink, 2.0));
  }
  font.setPointSizeF(copy_.kind == ElementKind::Word ? 9.5 : 11.0);
  font.setBold(!boxed);
  painter->setFont(font);
  painter->drawText(body.boundingRect(), Qt::AlignCenter, symbolText(copy_));
  // the ports: half arrows for power, full arrows for signals, pointing the way of power or signal
  for (const auto& p : ports_) {
    const PortAnchor a = portAnchor(copy_, p, size_);
    const QPointF at = toQt(a.position), out = toQt(a.outward);
    const bool hot = p.spec.name == highlighted_;
    painter->setPen(QPen(hot ? colours.hot : colours.portInk, hot ? 2.5 : 1.2));
    const QPointF stub = at + out * 10;
    painter->drawLine(at, stub);
    const bool power = p.spec.kind == PortKind::Power;
    const bool into = power ? p.spec.direction == bondgraph::PowerDirection::In
                            : p.spec.kind == PortKind::SignalIn;
    if (into)
      drawArrowHead(painter, at, -out, power, 7);
    else
      drawArrowHead(painter, stub, out, power, 7);
  }
  // the names under elements and blocks, the port labels of word models (and a marked port's)
  for (const auto& l : labels_) {
    if (!l.port.empty() && !diagram::hasPortLabels(copy_) && l.port != highlighted_) continue;
    const bool hot = !l.port.empty() && l.port == highlighted_;
    painter->setPen(hot ? colours.hot : ink);
    painter->setFont(labelFont(l.points));
    painter->drawText(l.box, Qt::AlignCenter, l.text);
  }
}

}  // namespace bondsim::modeller
