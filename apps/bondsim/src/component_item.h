#pragma once

#include <QFont>
#include <QGraphicsItem>
#include <optional>
#include <string>
#include <vector>

#include "bondsim/bondgraph/model.h"
#include "diagram_geometry.h"

namespace bondsim::modeller {

/// A component on the canvas: its symbol (letters for elements, a box with the title for word
/// models and blocks) and its ports (power ports as half-arrows, signal ports as full arrows).
class ComponentItem : public QGraphicsItem {
 public:
  /// An item drawing `component` with `ports` (declared, fixed or from its library).
  ComponentItem(const bondgraph::Component& component, std::vector<bondgraph::Port> ports);
  /// The component's name.
  const std::string& name() const { return name_; }
  /// The port whose anchor lies within `radius` of `scenePos`, if any.
  std::optional<std::string> portAt(QPointF scenePos, double radius = 8.0) const;
  /// The scene position of a port's anchor (the centre when there is no such port).
  QPointF portPosition(const std::string& port) const;
  /// The outward direction of a port, a unit vector in scene coordinates.
  QPointF portOutward(const std::string& port) const;
  /// Marks one port (e.g. from a Build error); "" clears it.
  void highlightPort(const std::string& port);
  /// The marked port ("" when none).
  const std::string& highlightedPort() const { return highlighted_; }
  /// The centre where the component was placed (before a drag).
  QPointF placedAt() const { return placed_; }
  /// The symbol's outline in scene coordinates (turned like the placement).
  QRectF bodyRect() const;
  /// The boxes of the texts drawn beside the symbol (its name, its port labels), scene
  /// coordinates, each as wide as its text in the font it is drawn with.
  std::vector<QRectF> labelRects() const;
  /// The outline, canvas units around the centre.
  QRectF boundingRect() const override;
  /// Draws the symbol and ports.
  void paint(QPainter* painter, const QStyleOptionGraphicsItem* option, QWidget* widget) override;

 private:
  bondgraph::Component copy_;  ///< placement, kind, name (no inline document)
  std::string name_;
  std::vector<bondgraph::Port> ports_;
  SymbolSize size_;
  QPointF placed_;
  std::string highlighted_;
  struct Label {
    QRectF box;        ///< item coordinates
    QString text;      ///< what it says
    double points;     ///< font size
    std::string port;  ///< the port it names ("" for the component's name)
  };
  std::vector<Label> labels_;
};

/// Draws a half arrow (power) or a full arrow (signal) whose tip is at `tip`, pointing along `dir`.
void drawArrowHead(QPainter* painter, QPointF tip, QPointF dir, bool half, double length = 9.0);

}  // namespace bondsim::modeller
