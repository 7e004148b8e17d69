#include "bondsim/ui/plot_style.h"

#include <algorithm>
#include <cmath>

namespace bondsim::ui {

namespace {

// Tableau 10, blue and red first: a qualitative palette that stays readable on white
const QColor kPalette[kPaletteSize] = {
    QColor(31, 119, 180),  QColor(214, 39, 40), QColor(44, 160, 44),   QColor(255, 127, 14),
    QColor(148, 103, 189), QColor(140, 86, 75), QColor(227, 119, 194), QColor(127, 127, 127),
    QColor(188, 189, 34),  QColor(23, 190, 207)};

}  // namespace

QColor seriesColour(std::size_t index) {
  return kPalette[index % kPaletteSize];
}

Qt::PenStyle seriesStyle(std::size_t index) {
  const Qt::PenStyle styles[] = {Qt::SolidLine, Qt::DashLine, Qt::DotLine, Qt::DashDotLine};
  return styles[(index / kPaletteSize) % 4];
}

QPen seriesPen(std::size_t index, double width) {
  QPen pen(seriesColour(index), width, seriesStyle(index));
  pen.setCapStyle(Qt::FlatCap);
  return pen;
}

double niceStep(double lo, double hi, int target) {
  if (!(hi > lo) || !std::isfinite(hi - lo) || target < 1) return 0.0;
  const double raw = (hi - lo) / target;
  const double p = std::pow(10.0, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 5.0})
    if (m * p >= raw * (1 - 1e-12)) return m * p;
  return 10.0 * p;
}

QString tickFormat(double step, double magnitude) {
  const double mag = std::max(std::abs(magnitude), step);
  if (mag >= 1e5 || mag < 1e-3) return "%.3g";
  const int decimals = std::max(0, static_cast<int>(std::ceil(-std::log10(step) - 1e-9)));
  return QString("%.%1f").arg(decimals);
}

QString tickLabel(double value, double step, double magnitude) {
  if (std::abs(value) < step * 1e-9) value = 0.0;
  QString text = QString::asprintf(tickFormat(step, magnitude).toLatin1().constData(), value);
  // "5e-07" -> "5e-7", "2e+05" -> "2e5"
  const qsizetype e = text.indexOf('e');
  if (e < 0) return text;
  QString exponent = text.mid(e + 1);
  const bool negative = exponent.startsWith('-');
  if (negative || exponent.startsWith('+')) exponent.remove(0, 1);
  while (exponent.size() > 1 && exponent.startsWith('0')) exponent.remove(0, 1);
  return text.left(e + 1) + (negative ? "-" : "") + exponent;
}

}  // namespace bondsim::ui
