#pragma once

#include <QGraphicsScene>
#include <optional>

#include "bondsim/dae/compiled_model.h"
#include "document_path.h"
#include "model_edits.h"
#include "power_flow.h"

class QGraphicsLineItem;

namespace bondsim::modeller {

class ComponentItem;
class ModelDocument;

/// The canvas of one document of a model: it draws the document's components, ports,
/// connections and (inside a word model) the boundary with the document ports, and turns
/// mouse gestures into commands: drag from port to port draws a connection, moving items
/// moves components (snapped to the grid), corner handles edit routes.
class DiagramScene : public QGraphicsScene {
  Q_OBJECT

 public:
  /// A scene showing the document at `path` of `doc`.
  DiagramScene(ModelDocument* doc, DocumentPath path, QObject* parent = nullptr);
  /// The document shown.
  const DocumentPath& path() const { return path_; }
  /// Shows another document of the same model.
  void setPath(DocumentPath path);
  /// Redraws everything from the model now (selection is kept by name).
  void rebuild();
  /// Shows the causal strokes of a Build of this model (ModelInfo::causality) until the model
  /// changes; an empty list hides them.
  void setCausality(std::vector<dae::PortCausality> causality);
  /// Colours every bond by its mean |power| over a run, with a legend (Model > Power Flow),
  /// until the model changes; an empty flow takes the colours away.
  void setPowerFlow(PowerFlow flow);
  /// The Power Flow shown (empty when none).
  const PowerFlow& powerFlow() const { return powerFlow_; }
  /// The selected components and connections.
  Selection selection() const;
  /// The selected component names, in selection order.
  std::vector<std::string> selectedComponents() const;
  /// Selects only `component` (and marks `port` when not empty); false when there is none.
  bool selectComponent(const std::string& component, const std::string& port = {});
  /// The item of a component, or nullptr.
  ComponentItem* componentItem(const std::string& name) const;
  /// The scene position of a port ("" component = document port).
  std::optional<QPointF> portPosition(const bondgraph::EndPoint& end) const;
  /// The end point under `scenePos`, if any (component ports and document ports).
  std::optional<bondgraph::EndPoint> endPointAt(QPointF scenePos) const;
  /// Grid spacing for snapping, canvas units (0 = off).
  double grid() const { return grid_; }
  /// Sets the grid spacing (0 switches snapping off).
  void setGrid(double grid) { grid_ = grid; }
  /// Emulates the user dragging from one port to another (what the mouse does); returns
  /// the refusal reason, also emitted as a status message.
  EditResult dragConnection(const bondgraph::EndPoint& from, const bondgraph::EndPoint& to);

 Q_SIGNALS:
  /// A message for the status bar (e.g. why a connection was refused).
  void statusMessage(const QString& text);
  /// A component was double-clicked.
  void componentActivated(const QString& name);

 protected:
  /// Starts a connection when the press is on a port.
  void mousePressEvent(QGraphicsSceneMouseEvent* event) override;
  /// Follows a connection being drawn.
  void mouseMoveEvent(QGraphicsSceneMouseEvent* event) override;
  /// Finishes a connection or a move.
  void mouseReleaseEvent(QGraphicsSceneMouseEvent* event) override;
  /// Opens a component.
  void mouseDoubleClickEvent(QGraphicsSceneMouseEvent* event) override;
  /// The grid.
  void drawBackground(QPainter* painter, const QRectF& rect) override;
  /// A new palette redraws the diagram in its colours (diagramColours).
  bool event(QEvent* event) override;

 private:
  void scheduleRebuild();
  void finishMove();

  ModelDocument* doc_;
  DocumentPath path_;
  std::vector<dae::PortCausality> causality_;  // of the last Build, until an edit
  PowerFlow powerFlow_;                        // of the last run, until an edit
  double grid_ = 10.0;
  bool rebuildPending_ = false;
  std::optional<bondgraph::EndPoint> dragFrom_;
  QGraphicsLineItem* rubberLine_ = nullptr;
};

}  // namespace bondsim::modeller
