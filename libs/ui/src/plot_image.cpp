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
#include "bondsim/ui/plot_style.h"

namespace bondsim::ui {

namespace {

struct Range {
  double lo = std::numeric_limits<double>::infinity();
  double hi = -std::numeric_limits<double>::infinity();
  void add(double v) {
    if (!std::isfinite(v)) return;
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
  // a usable, non-empty span
  void settle() {
    if (!std::isfinite(lo)) lo = 0.0, hi = 1.0;
    if (hi - lo < 1e-300) {
      const double pad = std::max(std::abs(lo) * 0.05, 1e-12);
      lo -= pad;
      hi += pad;
    }
  }
};

QString tickText(double v, double step) {
  if (std::abs(v) < step * 1e-9) v = 0.0;
  const double mag = std::max(std::abs(v), step);
  if (mag >= 1e5 || mag < 1e-3) return QString::number(v, 'g', 4);
  const int decimals = std::max(0, static_cast<int>(std::ceil(-std::log10(step) - 1e-9)));
  return QString::number(v, 'f', decimals);
}

}  // namespace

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

  Range xr, yr;
  for (const PlotSeries& s : plot.series) {
    for (double v : s.x) xr.add(v);
    for (double v : s.y) yr.add(v);
  }
  xr.settle();
  yr.settle();

  // plot area inside margins for labels and legend
  const int left = fm.horizontalAdvance("-0.000000") + fm.height() + 12;
  const int right = 16;
  const int top = fm.height() * 2 + 8;
  const int bottom = fm.height() * 3 + 8;
  QRectF area(left, top, width - left - right, height - top - bottom);
  if (plot.equalAspect) {
    // same metres per pixel on both axes
    const double sx = (xr.hi - xr.lo) / area.width();
    const double sy = (yr.hi - yr.lo) / area.height();
    if (sx > sy) {
      const double mid = (yr.lo + yr.hi) / 2, half = sx * area.height() / 2;
      yr.lo = mid - half, yr.hi = mid + half;
    } else {
      const double mid = (xr.lo + xr.hi) / 2, half = sy * area.width() / 2;
      xr.lo = mid - half, xr.hi = mid + half;
    }
  }
  auto px = [&](double x) { return area.left() + (x - xr.lo) / (xr.hi - xr.lo) * area.width(); };
  auto py = [&](double y) { return area.bottom() - (y - yr.lo) / (yr.hi - yr.lo) * area.height(); };

  // grid, ticks and tick labels
  painter.setPen(QPen(QColor(225, 225, 225), 1));
  const auto xt = niceTicks(xr.lo, xr.hi, 8);
  const auto yt = niceTicks(yr.lo, yr.hi, 6);
  for (double v : xt) painter.drawLine(QPointF(px(v), area.top()), QPointF(px(v), area.bottom()));
  for (double v : yt) painter.drawLine(QPointF(area.left(), py(v)), QPointF(area.right(), py(v)));
  painter.setPen(Qt::black);
  painter.drawRect(area);
  const double xstep = xt.size() > 1 ? xt[1] - xt[0] : 1.0;
  const double ystep = yt.size() > 1 ? yt[1] - yt[0] : 1.0;
  for (double v : xt) {
    const QString s = tickText(v, xstep);
    painter.drawText(QPointF(px(v) - fm.horizontalAdvance(s) / 2.0, area.bottom() + fm.height()),
                     s);
  }
  for (double v : yt) {
    const QString s = tickText(v, ystep);
    painter.drawText(QPointF(area.left() - fm.horizontalAdvance(s) - 4, py(v) + fm.ascent() / 2.0),
                     s);
  }

  // title and axis labels
  const QString title = QString::fromStdString(plot.title);
  painter.drawText(QPointF((width - fm.horizontalAdvance(title)) / 2.0, fm.height() + 2), title);
  const QString xl = QString::fromStdString(plot.xLabel);
  painter.drawText(QPointF(area.center().x() - fm.horizontalAdvance(xl) / 2.0,
                           area.bottom() + fm.height() * 2 + 4),
                   xl);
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

  // legend along the bottom
  double lx = area.left();
  const double ly = height - fm.height() / 2.0 - 2;
  for (size_t i = 0; i < plot.series.size(); ++i) {
    const QString name = QString::fromStdString(plot.series[i].name);
    painter.setPen(seriesPen(i, 3));
    painter.drawLine(QPointF(lx, ly - fm.ascent() / 3.0), QPointF(lx + 18, ly - fm.ascent() / 3.0));
    painter.setPen(Qt::black);
    painter.drawText(QPointF(lx + 22, ly), name);
    lx += 34 + fm.horizontalAdvance(name);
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
