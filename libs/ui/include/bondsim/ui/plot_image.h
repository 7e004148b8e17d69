#pragma once

#include <QFontMetrics>
#include <QImage>
#include <QRectF>
#include <QString>
#include <vector>

#include "bondsim/ui/plot_data.h"

namespace bondsim::ui {

/// Where drawPlot puts things in a `width` x `height` px image, in px: the plot area, the x
/// axis label under the tick labels, and each legend entry (a line sample and the curve's name)
/// in rows under that, wrapped to the image's width.
struct PlotLayout {
  QRectF area;                 ///< the frame the curves are drawn in
  QRectF xLabel;               ///< the x axis label's text box
  std::vector<QRectF> legend;  ///< one box per curve, plot.series order
};

/// The layout of `plot` at `width` x `height` px with the font of `fm`.
PlotLayout plotLayout(const PlotData& plot, int width, int height, const QFontMetrics& fm);

/// Draws a plot into an image with QPainter: axes with ticks, grid, labels,
/// legend and curves. Needs a QGuiApplication (the offscreen platform will do).
QImage drawPlot(const PlotData& plot, int width, int height);

/// Draws a plot and saves it as PNG; throws std::runtime_error naming the file on failure.
void savePlotPng(const PlotData& plot, int width, int height, const QString& file);

/// "Nice" tick positions covering [lo, hi]: about `target` steps of 1, 2 or 5 x 10^k.
std::vector<double> niceTicks(double lo, double hi, int target);

}  // namespace bondsim::ui
