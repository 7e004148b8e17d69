#pragma once

#include <QGraphicsView>

namespace bondsim::modeller {

/// The MIME type of palette items: "kind:<file-format kind>" or "library:<folder>|<Name>".
inline constexpr const char* kPaletteMimeType = "application/x-bondsim-palette-item";

/// A canvas view that zooms (Ctrl+wheel, zoomBy), pans (middle mouse button or scroll bars),
/// selects with a rubber band and accepts palette items dropped on it.
class DiagramView : public QGraphicsView {
  Q_OBJECT

 public:
  /// A view of `scene`.
  explicit DiagramView(QGraphicsScene* scene, QWidget* parent = nullptr);
  /// Zooms by `factor` (> 1 zooms in).
  void zoomBy(double factor);
  /// The current zoom factor (1 = 100 %).
  double zoom() const;
  /// Shows the whole diagram with a margin of kFitMargin px, zoomed to at most kFitMaxZoom, and
  /// keeps it fitted when the view is resized until the user zooms or pans.
  void fitDiagram();
  /// Whether the view still follows fitDiagram (no zoom or pan since).
  bool isFitted() const { return fitted_; }
  /// Where the view looks: zoom, centre (scene coordinates) and whether it follows the fit.
  struct Look {
    QTransform transform;  ///< the zoom
    QPointF centre;        ///< scene point in the middle of the viewport
    bool fitted = true;    ///< refit on resize
  };
  /// The current look.
  Look look() const;
  /// Goes back to a look taken before (refits a fitted one to the view's size).
  void setLook(const Look& look);
  /// The margin fitDiagram leaves around the diagram, viewport pixels.
  static constexpr int kFitMargin = 12;
  /// The largest zoom fitDiagram picks (small diagrams are not blown up).
  static constexpr double kFitMaxZoom = 1.5;

 Q_SIGNALS:
  /// A palette item was dropped at `scenePos`.
  void paletteItemDropped(const QString& item, QPointF scenePos);

 protected:
  /// Refits a fitted view to its new size.
  void resizeEvent(QResizeEvent* event) override;
  /// Ctrl+wheel zooms.
  void wheelEvent(QWheelEvent* event) override;
  /// The middle button pans.
  void mousePressEvent(QMouseEvent* event) override;
  /// Ends panning.
  void mouseReleaseEvent(QMouseEvent* event) override;
  /// Accepts palette items.
  void dragEnterEvent(QDragEnterEvent* event) override;
  /// Accepts palette items.
  void dragMoveEvent(QDragMoveEvent* event) override;
  /// Places a palette item.
  void dropEvent(QDropEvent* event) override;

 private:
  bool fitted_ = false;
};

}  // namespace bondsim::modeller
