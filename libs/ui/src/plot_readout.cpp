#include "bondsim/ui/plot_readout.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace bondsim::ui {

double valueAt(const PlotSeries& s, double x) {
  constexpr double kNone = std::numeric_limits<double>::quiet_NaN();
  const std::size_t n = std::min(s.x.size(), s.y.size());
  if (n == 0 || !std::isfinite(x) || x < s.x.front() || x > s.x[n - 1]) return kNone;
  const auto end = s.x.begin() + static_cast<std::ptrdiff_t>(n);
  const auto hi = std::lower_bound(s.x.begin(), end, x);
  if (hi == end) return kNone;
  const std::size_t k = static_cast<std::size_t>(hi - s.x.begin());
  if (s.x[k] == x || k == 0) return s.y[k];
  const double x0 = s.x[k - 1], x1 = s.x[k];
  if (!(x1 > x0)) return kNone;  // not ascending
  return s.y[k - 1] + (s.y[k] - s.y[k - 1]) * (x - x0) / (x1 - x0);
}

QString readoutText(const PlotData& plot, const std::vector<bool>& shown, double x) {
  const QString xName =
      plot.xLabel.empty() ? QStringLiteral("x") : QString::fromStdString(plot.xLabel);
  QString text = xName + " = " + QString::number(x, 'g', 4);
  for (std::size_t i = 0; i < plot.series.size(); ++i) {
    if (i < shown.size() && !shown[i]) continue;
    const PlotSeries& s = plot.series[i];
    const double y = valueAt(s, x);
    if (!std::isfinite(y)) continue;
    text += '\n' + QString::fromStdString(s.name) + " = " + QString::number(y, 'g', 4);
    if (!s.unit.empty()) text += ' ' + QString::fromStdString(s.unit);
  }
  return text;
}

}  // namespace bondsim::ui
