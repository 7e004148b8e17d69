#include "bondsim/ui/plot_axes.h"

#include <algorithm>

namespace bondsim::ui {

AxisGroups groupByUnit(const PlotData& plot) {
  AxisGroups groups;
  for (const PlotSeries& s : plot.series) {
    const std::string unit = plot.equalAspect ? std::string() : s.unit;
    auto it = std::find(groups.units.begin(), groups.units.end(), unit);
    if (it == groups.units.end()) it = groups.units.insert(groups.units.end(), unit);
    groups.axisOf.push_back(static_cast<int>(it - groups.units.begin()));
  }
  if (groups.units.empty()) groups.units.push_back({});
  return groups;
}

std::string axisTitle(const PlotData& plot, const AxisGroups& groups, int axis) {
  if (axis < 0 || axis >= static_cast<int>(groups.units.size())) return {};
  const std::string& unit = groups.units[axis];
  if (groups.units.size() == 1 && unit.empty()) return plot.yLabel;
  // name up to three curves, then an ellipsis
  std::string names;
  int named = 0;
  for (std::size_t i = 0; i < plot.series.size() && i < groups.axisOf.size(); ++i) {
    if (groups.axisOf[i] != axis) continue;
    if (named == 3) {
      names += ", ...";
      break;
    }
    names += (named++ > 0 ? ", " : "") + plot.series[i].name;
  }
  return names + (unit.empty() ? " (unit unknown)" : " [" + unit + "]");
}

}  // namespace bondsim::ui
