#include "bondsim/ui/plot_ranges.h"

#include <algorithm>
#include <cmath>

#include "bondsim/ui/plot_style.h"

namespace bondsim::ui {

PlotRanges plotRanges(const PlotData& plot, const std::vector<bool>& shown,
                      const std::vector<int>& axisOf, std::size_t axes, double width,
                      double height) {
  axes = std::max<std::size_t>(axes, 1);
  double x0 = INFINITY, x1 = -INFINITY;
  std::vector<double> lo(axes, INFINITY), hi(axes, -INFINITY);
  for (std::size_t i = 0; i < plot.series.size(); ++i) {
    if (i < shown.size() && !shown[i]) continue;
    const std::size_t a = i < axisOf.size() ? static_cast<std::size_t>(axisOf[i]) : 0;
    if (a >= axes) continue;
    const PlotSeries& s = plot.series[i];
    for (std::size_t k = 0; k < s.x.size() && k < s.y.size(); ++k) {
      if (!std::isfinite(s.x[k]) || !std::isfinite(s.y[k])) continue;
      x0 = std::min(x0, s.x[k]);
      x1 = std::max(x1, s.x[k]);
      lo[a] = std::min(lo[a], s.y[k]);
      hi[a] = std::max(hi[a], s.y[k]);
    }
  }
  if (!(x0 <= x1)) x0 = 0, x1 = 1;
  if (x1 - x0 < 1e-12) x0 -= 0.5, x1 += 0.5;
  for (std::size_t a = 0; a < axes; ++a) {
    if (!(lo[a] <= hi[a])) lo[a] = 0, hi[a] = 1;
    if (hi[a] - lo[a] < 1e-12) lo[a] -= 0.5, hi[a] += 0.5;
  }
  if (plot.equalAspect) {
    // the same units per pixel on both axes, centred on the data, with 4 % room around it
    double &y0 = lo.front(), &y1 = hi.front();
    const double mx = 0.04 * (x1 - x0), my = 0.04 * (y1 - y0);
    x0 -= mx, x1 += mx, y0 -= my, y1 += my;
    const double w = std::max(width, 1.0), h = std::max(height, 1.0);
    const double scale = std::max((x1 - x0) / w, (y1 - y0) / h);
    const double cx = 0.5 * (x0 + x1), cy = 0.5 * (y0 + y1);
    x0 = cx - 0.5 * scale * w, x1 = cx + 0.5 * scale * w;
    y0 = cy - 0.5 * scale * h, y1 = cy + 0.5 * scale * h;
  } else {
    // a little room above and below, out to whole ticks
    for (std::size_t a = 0; a < axes; ++a) {
      const double my = 0.05 * (hi[a] - lo[a]);
      lo[a] -= my, hi[a] += my;
      const double step = niceStep(lo[a], hi[a], 6);
      if (step > 0) {
        lo[a] = std::floor(lo[a] / step + 1e-9) * step;
        hi[a] = std::ceil(hi[a] / step - 1e-9) * step;
      }
    }
  }
  PlotRanges out;
  out.x = {x0, x1};
  for (std::size_t a = 0; a < axes; ++a) out.y.emplace_back(lo[a], hi[a]);
  return out;
}

}  // namespace bondsim::ui
