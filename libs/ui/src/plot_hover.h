#pragma once

#include <QObject>
#include <QPointF>
#include <QString>
#include <functional>

class QChartView;
class QGraphicsLineItem;
class QLabel;

namespace bondsim::ui {

/// The hover read-out of a chart view: while the mouse is over the plot area a crosshair
/// (dashed lines through the cursor) follows it and a label beside the cursor shows the text
/// that `textAt` gives for the cursor's chart position; leaving the plot area hides both.
class PlotHover : public QObject {
 public:
  /// Watches `view`'s viewport; `textAt` gets the cursor in chart coordinates (px).
  PlotHover(QChartView* view, std::function<QString(QPointF)> textAt);
  /// Shows the read-out for the viewport position `pos` (px), or hides it outside the plot area.
  void showAt(QPoint pos);
  /// Hides the crosshair and the label.
  void hide();
  /// Whether the crosshair is shown.
  bool isShown() const;
  /// The label's text ("" when hidden).
  QString text() const;
  /// Re-colours the crosshair and the label from the view's palette.
  void applyPalette();

 protected:
  bool eventFilter(QObject* watched, QEvent* event) override;

 private:
  QChartView* view_;
  std::function<QString(QPointF)> textAt_;
  QGraphicsLineItem* vertical_;
  QGraphicsLineItem* horizontal_;
  QLabel* label_;
};

}  // namespace bondsim::ui
