#include "bondsim/ui/plot_image.h"

#include <QBuffer>
#include <QByteArray>
#include <QFontMetrics>
#include <QPainter>
#include <QPainterPath>
#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string_view>

#include "bondsim/files/atomic_file.h"
#include "bondsim/ui/plot_ranges.h"
#include "bondsim/ui/plot_style.h"

namespace bondsim::ui {

namespace {

constexpr double kSampleWidth = 18.0;  // the legend's line sample [px]
constexpr double kSampleGap = 4.0;     // between the sample and the name [px]
constexpr double kEntryGap = 12.0;     // between legend entries [px]

}  // namespace

PlotLayout plotLayout(const PlotData& plot, int width, int height, const QFontMetrics& fm) {
  PlotLayout layout;
  const double h = fm.height();
  const double left = fm.horizontalAdvance("-0.000000") + h + 12;
  const double right = 16, top = h * 2 + 8;
  // legend entries in rows, wrapped at the image's right margin
  std::vector<std::pair<int, double>> place;  // row, x of each entry
  int rows = plot.series.empty() ? 0 : 1;
  double x = left;
  for (const PlotSeries& s : plot.series) {
    const double w =
        kSampleWidth + kSampleGap + fm.horizontalAdvance(QString::fromStdString(s.name));
    if (x > left && x + w > width - right) {
      ++rows;
      x = left;
    }
    place.emplace_back(rows - 1, x);
    x += w + kEntryGap;
  }
  // under the area: the tick labels, the x label, then the legend rows
  const double bottom = h * (2 + rows) + 12;
  layout.area =
      QRectF(left, top, std::max(1.0, width - left - right), std::max(1.0, height - top - bottom));
  const QString xl = QString::fromStdString(plot.xLabel);
  const double xw = fm.horizontalAdvance(xl);
  layout.xLabel = QRectF(layout.area.center().x() - xw / 2, layout.area.bottom() + h + 4, xw, h);
  for (std::size_t i = 0; i < plot.series.size(); ++i) {
    const double w = kSampleWidth + kSampleGap +
                     fm.horizontalAdvance(QString::fromStdString(plot.series[i].name));
    layout.legend.emplace_back(place[i].second, layout.xLabel.bottom() + 4 + place[i].first * h, w,
                               h);
  }
  return layout;
}

std::vector<double> niceTicks(double lo, double hi, int target) {
  std::vector<double> ticks;
  const double step = niceStep(lo, hi, target);
  if (step <= 0) return ticks;
  for (double v = std::ceil(lo / step) * step; v <= hi + step * 1e-9; v += step)
    ticks.push_back(std::abs(v) < step * 1e-9 ? 0.0 : v);
  return ticks;
}

QImage drawPlot(const PlotData& plot, int width, int height) {
  QImage image(width, height, QImage::Format_RGB32);
  image.fill(Qt::white);
  QPainter painter(&image);
  painter.setRenderHint(QPainter::Antialiasing);
  const QFontMetrics fm(painter.font());

  const PlotLayout layout = plotLayout(plot, width, height, fm);
  const QRectF area = layout.area;
  // the widget's ranges: 5 % room out to whole ticks, or equal units per pixel
  const PlotRanges ranges = plotRanges(plot, {}, {}, 1, area.width(), area.height());
  const auto [x0, x1] = ranges.x;
  const auto [y0, y1] = ranges.y.front();
  auto px = [&](double x) { return area.left() + (x - x0) / (x1 - x0) * area.width(); };
  auto py = [&](double y) { return area.bottom() - (y - y0) / (y1 - y0) * area.height(); };

  // grid, ticks and tick labels
  painter.setPen(QPen(QColor(225, 225, 225), 1));
  const auto xt = niceTicks(x0, x1, 8);
  const auto yt = niceTicks(y0, y1, 6);
  for (double v : xt) painter.drawLine(QPointF(px(v), area.top()), QPointF(px(v), area.bottom()));
  for (double v : yt) painter.drawLine(QPointF(area.left(), py(v)), QPointF(area.right(), py(v)));
  painter.setPen(Qt::black);
  painter.drawRect(area);
  const double xstep = xt.size() > 1 ? xt[1] - xt[0] : 1.0;
  const double ystep = yt.size() > 1 ? yt[1] - yt[0] : 1.0;
  for (double v : xt) {
    const QString s = tickLabel(v, xstep, std::max(std::abs(x0), std::abs(x1)));
    painter.drawText(QPointF(px(v) - fm.horizontalAdvance(s) / 2.0, area.bottom() + fm.height()),
                     s);
  }
  for (double v : yt) {
    const QString s = tickLabel(v, ystep, std::max(std::abs(y0), std::abs(y1)));
    painter.drawText(QPointF(area.left() - fm.horizontalAdvance(s) - 4, py(v) + fm.ascent() / 2.0),
                     s);
  }

  // title and axis labels
  const QString title = QString::fromStdString(plot.title);
  painter.drawText(QPointF((width - fm.horizontalAdvance(title)) / 2.0, fm.height() + 2), title);
  painter.drawText(layout.xLabel, Qt::AlignCenter, QString::fromStdString(plot.xLabel));
  painter.save();
  painter.translate(fm.height(), area.center().y());
  painter.rotate(-90);
  const QString yl = QString::fromStdString(plot.yLabel);
  painter.drawText(QPointF(-fm.horizontalAdvance(yl) / 2.0, 0), yl);
  painter.restore();

  // curves, clipped to the area
  painter.setClipRect(area);
  for (size_t i = 0; i < plot.series.size(); ++i) {
    const PlotSeries& s = plot.series[i];
    QPainterPath path;
    bool pen = false;
    for (size_t k = 0; k < std::min(s.x.size(), s.y.size()); ++k) {
      if (!std::isfinite(s.x[k]) || !std::isfinite(s.y[k])) {
        pen = false;
        continue;
      }
      const QPointF p(px(s.x[k]), py(s.y[k]));
      if (s.markers) {
        path.addEllipse(p, 3.0, 3.0);
      } else {
        pen ? path.lineTo(p) : path.moveTo(p);
      }
      pen = true;
    }
    painter.setPen(s.markers ? QPen(seriesColour(i), 1.6) : seriesPen(i, 1.6));
    if (s.markers) painter.setBrush(seriesColour(i));
    painter.drawPath(path);
    painter.setBrush(Qt::NoBrush);
  }
  painter.setClipping(false);

  // legend in rows under the x label
  for (size_t i = 0; i < plot.series.size(); ++i) {
    const QRectF box = layout.legend[i];
    const double mid = box.center().y();
    painter.setPen(seriesPen(i, 3));
    painter.drawLine(QPointF(box.left(), mid), QPointF(box.left() + kSampleWidth, mid));
    painter.setPen(Qt::black);
    painter.drawText(box.adjusted(kSampleWidth + kSampleGap, 0, 0, 0),
                     Qt::AlignLeft | Qt::AlignVCenter, QString::fromStdString(plot.series[i].name));
  }
  return image;
}

void savePlotPng(const PlotData& plot, int width, int height, const QString& file) {
  if (width < 64 || height < 64) throw std::runtime_error("plot size must be at least 64x64");
  QByteArray png;
  QBuffer buffer(&png);
  buffer.open(QIODevice::WriteOnly);
  if (!drawPlot(plot, width, height).save(&buffer, "PNG")) {
    throw std::runtime_error(file.toStdString() + ": could not encode the PNG");
  }
  // never half a file, and never over a directory, FIFO or device
  files::writeFileAtomically(file.toStdString(), std::string_view(png.constData(), png.size()));
}

}  // namespace bondsim::ui
