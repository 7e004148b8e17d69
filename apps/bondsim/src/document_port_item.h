#pragma once

#include <QGraphicsItem>

#include "bondsim/bondgraph/model.h"

namespace bondsim::modeller {

/// A document port: a narrow rectangle on the document's boundary with its name and a half
/// arrow (power) or full arrow (signal) showing the way power or the signal goes inside.
class DocumentPortItem : public QGraphicsItem {
 public:
  /// Draws `port` at its stored position, facing `outward` (a unit vector: the boundary side
  /// it sits on, seen from inside).
  DocumentPortItem(const bondgraph::DocumentPort& port, bondgraph::Point outward);
  /// The port's name.
  const std::string& name() const { return port_.port.spec.name; }
  /// Where connections attach (the port's position).
  QPointF anchor() const { return pos(); }
  /// The box of its name, scene coordinates, as wide as the text.
  QRectF labelRect() const;
  /// The rectangle and its label.
  QRectF boundingRect() const override;
  /// Draws the port.
  void paint(QPainter* painter, const QStyleOptionGraphicsItem* option, QWidget* widget) override;

 private:
  bondgraph::DocumentPort port_;
  bondgraph::Point outward_;
  QRectF label_;  ///< item coordinates
};

}  // namespace bondsim::modeller
