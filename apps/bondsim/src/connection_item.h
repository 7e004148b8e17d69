#pragma once

#include <QColor>
#include <QGraphicsItem>
#include <functional>
#include <vector>

#include "model_edits.h"

namespace bondsim::modeller {

/// A bond (with a half arrow at its `to` end, showing the power direction) or a signal line
/// (full arrow). When selected its corners show handles: drag one to move it, double-click a
/// segment to add a corner, double-click a corner to remove it.
class ConnectionItem : public QGraphicsItem {
 public:
  /// Called with the new corner points after the user changed the route.
  using RouteEdited = std::function<void(ConnectionRef, std::vector<bondgraph::Point>)>;
  /// A connection `ref` drawn through `points` (start, corners, end), scene coordinates.
  ConnectionItem(ConnectionRef ref, std::vector<QPointF> points, RouteEdited onEdit);
  /// Which connection this is.
  ConnectionRef ref() const { return ref_; }
  /// The points drawn: start, corners, end.
  const std::vector<QPointF>& points() const { return points_; }
  /// Bounds of the line, its arrow and handles.
  QRectF boundingRect() const override;
  /// The line only, widened for picking.
  QPainterPath shape() const override;
  /// Shows the causal stroke at the start (-1), the end (+1) or nowhere (0); `derivative`
  /// draws it in the alert colour (a storage element in derivative causality).
  void setCausalStroke(int end, bool derivative);
  /// The causal stroke's end (-1, +1 or 0).
  int causalStrokeEnd() const { return strokeEnd_; }
  /// Draws the bond thick in `colour` (Model > Power Flow); an invalid colour draws it as usual.
  void setPowerColour(const QColor& colour);
  /// The Power Flow colour (invalid when none).
  const QColor& powerColour() const { return powerColour_; }
  /// Draws line, arrow, causal stroke and (when selected) corner handles.
  void paint(QPainter* painter, const QStyleOptionGraphicsItem* option, QWidget* widget) override;

 protected:
  /// Starts dragging a corner handle.
  void mousePressEvent(QGraphicsSceneMouseEvent* event) override;
  /// Moves the dragged corner.
  void mouseMoveEvent(QGraphicsSceneMouseEvent* event) override;
  /// Ends the drag and reports the new route.
  void mouseReleaseEvent(QGraphicsSceneMouseEvent* event) override;
  /// Adds or removes a corner.
  void mouseDoubleClickEvent(QGraphicsSceneMouseEvent* event) override;

 private:
  int handleAt(QPointF p) const;
  std::vector<bondgraph::Point> route() const;

  ConnectionRef ref_;
  std::vector<QPointF> points_;
  RouteEdited onEdit_;
  int dragging_ = -1;
  int strokeEnd_ = 0;
  bool derivative_ = false;
  QColor powerColour_;
};

}  // namespace bondsim::modeller
