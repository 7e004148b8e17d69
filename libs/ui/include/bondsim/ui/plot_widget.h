#pragma once

#include <QRectF>
#include <QString>
#include <QWidget>
#include <vector>

#include "bondsim/ui/plot_data.h"

class QChart;
class QChartView;
class QLineSeries;
class QListWidget;
class QListWidgetItem;
class QValueAxis;

namespace bondsim::ui {

/// A live plot of one or more curves on Qt Charts: points are appended while a run goes on,
/// the view zooms with a rubber band (and the wheel), and the data export as PNG and CSV.
/// Beside the chart a legend lists every curve by name in its colour and line style (a
/// qualitative palette of 10, dashed and dotted past 10); a click on an entry hides or shows
/// that curve, and the axes follow the curves shown. Ticks fall on 1, 2 or 5 x 10^k.
class PlotWidget : public QWidget {
  Q_OBJECT

 public:
  /// An empty plot.
  explicit PlotWidget(QWidget* parent = nullptr);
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
  /// Zooms by `factor` (> 1 zooms in) about the centre.
  void zoomBy(double factor);
  /// Shows all points again.
  void resetZoom();
  /// Writes the widget as a PNG picture; throws std::runtime_error naming the file on failure.
  void exportPng(const QString& file) const;
  /// Writes the curves as CSV ("x,<name>..." for curves sharing x, else x/y column pairs);
  /// throws std::runtime_error naming the file on failure.
  void exportCsv(const QString& file) const;
  /// The CSV text exportCsv writes.
  QString csvText() const;
  /// The chart, for tests and styling.
  QChart* chart() const { return chart_; }
  /// The legend beside the chart: one entry per curve, in order.
  QListWidget* legend() const { return legend_; }
  /// Whether curve `series` is shown (false for an index out of range).
  bool isSeriesVisible(int series) const;
  /// Shows or hides curve `series` (what a click on its legend entry does) and rescales.
  void setSeriesVisible(int series, bool visible);
  /// The distance between ticks on the x (Qt::Horizontal) or y axis.
  double tickStep(Qt::Orientation axis) const;

 private:
  void rebuildSeries();
  void rescale();
  void updateTicks();
  void styleEntry(int series);

  PlotData data_;
  std::vector<std::size_t> shown_;  ///< points already pushed to each QLineSeries
  QChart* chart_;
  QChartView* view_;
  QValueAxis* xAxis_;
  QValueAxis* yAxis_;
  std::vector<QLineSeries*> series_;
  QListWidget* legend_;
  QRectF lastArea_;         ///< plot area of the last equal-aspect rescale, px
  bool rescaling_ = false;  ///< guards against re-entry from plotAreaChanged
};

}  // namespace bondsim::ui
