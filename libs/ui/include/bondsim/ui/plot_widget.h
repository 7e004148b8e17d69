#pragma once

#include <QRectF>
#include <QString>
#include <QWidget>
#include <memory>
#include <vector>

#include "bondsim/ui/plot_data.h"
#include "bondsim/ui/plot_marker.h"

class QChart;
class QEvent;
class QResizeEvent;
class QChartView;
class QLineSeries;
class QListWidget;
class QListWidgetItem;
class QValueAxis;

namespace bondsim::ui {

class PlotHover;
class PlotLegend;
class PlotMarkers;

/// A live plot of one or more curves on Qt Charts: points are appended while a run goes on,
/// the view zooms with a rubber band (and the wheel), and the plot exports as PNG, SVG, PDF
/// and CSV. Beside the chart a legend lists every curve by name in its colour and line style
/// (a qualitative palette of 10, dashed and dotted past 10); a click on an entry hides or shows
/// that curve, and the axes follow the curves shown. Curves of different units get y axes of
/// their own (left, right, left...; see groupByUnit). Ticks fall on 1, 2 or 5 x 10^k. Over
/// the plot area a crosshair follows the mouse and a read-out gives each shown curve's value
/// at the cursor's x. The colours follow the widget's palette (a dark palette gives a dark plot).
class PlotWidget : public QWidget {
  Q_OBJECT

 public:
  /// Below this width (px) the legend goes under the chart, its entries in rows.
  static constexpr int kNarrowWidth = 400;
  /// An empty plot.
  explicit PlotWidget(QWidget* parent = nullptr);
  ~PlotWidget() override;
  /// Replaces everything by `plot` (title, labels, curves) and rescales.
  void setData(const PlotData& plot);
  /// Removes all points but keeps the curves, their names and the labels.
  void clearPoints();
  /// Appends one point to curve `series` (0-based); out-of-range indices are ignored.
  void appendPoint(int series, double x, double y);
  /// Pushes the appended points to the chart and rescales (call at screen rate, not per point).
  void refresh();
  /// Everything shown: title, labels and the points of every curve.
  const PlotData& data() const { return data_; }
  /// Adds a vertical marker at `x` (x-axis units) labelled `label` at the top, e.g. a live
  /// parameter change "U = 5" at its time; setData and clearPoints keep the markers.
  void addMarker(double x, const QString& label);
  /// Removes every marker.
  void clearMarkers();
  /// The markers, in the order added.
  const std::vector<PlotMarker>& markers() const;
  /// Zooms by `factor` (> 1 zooms in) about the centre.
  void zoomBy(double factor);
  /// Shows all points again.
  void resetZoom();
  /// Writes the widget as a PNG picture; throws std::runtime_error naming the file on failure.
  void exportPng(const QString& file) const;
  /// Writes the plot as drawn as an SVG picture; throws std::runtime_error naming the file.
  void exportSvg(const QString& file);
  /// Writes the plot as drawn as a one-page PDF; throws std::runtime_error naming the file.
  void exportPdf(const QString& file);
  /// Writes the plot as a PNG, SVG or PDF picture by the file's suffix; throws
  /// std::runtime_error naming the file for any other suffix or when it cannot be written.
  void exportPicture(const QString& file);
  /// Writes the curves as CSV ("x,<name>..." for curves sharing x, else x/y column pairs);
  /// throws std::runtime_error naming the file on failure.
  void exportCsv(const QString& file) const;
  /// The CSV text exportCsv writes.
  QString csvText() const;
  /// The chart, for tests and styling.
  QChart* chart() const { return chart_; }
  /// The legend beside the chart: one entry per curve, in order.
  QListWidget* legend() const;
  /// Whether curve `series` is shown (false for an index out of range).
  bool isSeriesVisible(int series) const;
  /// Shows or hides curve `series` (what a click on its legend entry does) and rescales.
  void setSeriesVisible(int series, bool visible);
  /// The distance between ticks on the x (Qt::Horizontal) or first y axis.
  double tickStep(Qt::Orientation axis) const;
  /// The y axes, one per unit (see groupByUnit), in order.
  const std::vector<QValueAxis*>& yAxes() const { return yAxes_; }
  /// The index into yAxes() of curve `series` (-1 for an index out of range).
  int axisOfSeries(int series) const;
  /// The hover read-out for the viewport position `pos` of the chart view (px), as the mouse
  /// shows it; "" outside the plot area.
  QString hoverAt(QPoint pos);
  /// The read-out shown now ("" when the mouse is not over the plot area).
  QString hoverText() const;
  /// Whether the crosshair is shown.
  bool isCrosshairShown() const;
  /// Whether the legend is under the chart (a narrow widget) rather than beside it.
  bool isLegendBelow() const;
  /// The chart view (its viewport takes the mouse).
  QChartView* view() const { return view_; }

 protected:
  void changeEvent(QEvent* event) override;
  void resizeEvent(QResizeEvent* event) override;

 private:
  void applyPalette();
  void placeLegend();
  void rebuildSeries();
  void rescale();
  void updateTicks();

  PlotData data_;
  std::vector<std::size_t> shown_;  ///< points already pushed to each QLineSeries
  QChart* chart_;
  QChartView* view_;
  QValueAxis* xAxis_;
  std::vector<QValueAxis*> yAxes_;
  std::vector<int> axisOf_;  ///< y axis of each curve
  std::vector<QLineSeries*> series_;
  PlotLegend* legend_;
  PlotHover* hover_;
  std::unique_ptr<PlotMarkers> markers_;
  QRectF lastArea_;           ///< plot area of the last equal-aspect rescale, px
  bool rescaling_ = false;    ///< guards against re-entry from plotAreaChanged
  bool legendBelow_ = false;  ///< the legend is under the chart
};

}  // namespace bondsim::ui
