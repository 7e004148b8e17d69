#include "bondsim/ui/plot_axes.h"

namespace bondsim::ui {

AxisGroups groupByUnit(const PlotData& plot) {
  AxisGroups groups;
  for (const PlotSeries& s : plot.series) {
    const std::string unit = plot.equalAspect ? std::string() : s.unit;
    const std::string quantity = plot.equalAspect || !unit.empty() ? std::string() : s.quantity;
    std::size_t a = 0;
    while (a < groups.units.size() && (groups.units[a] != unit || groups.quantities[a] != quantity))
      ++a;
    if (a == groups.units.size()) {
      groups.units.push_back(unit);
      groups.quantities.push_back(quantity);
    }
    groups.axisOf.push_back(static_cast<int>(a));
  }
  if (groups.units.empty()) {
    groups.units.push_back({});
    groups.quantities.push_back({});
  }
  return groups;
}

std::string axisTitle(const PlotData& plot, const AxisGroups& groups, int axis) {
  if (axis < 0 || axis >= static_cast<int>(groups.units.size())) return {};
  const std::string& unit = groups.units[axis];
  const std::string& quantity = groups.quantities[axis];
  if (groups.units.size() == 1 && unit.empty() && quantity.empty()) return plot.yLabel;
  // name up to two curves, then an ellipsis
  std::string names;
  int named = 0;
  for (std::size_t i = 0; i < plot.series.size() && i < groups.axisOf.size(); ++i) {
    if (groups.axisOf[i] != axis) continue;
    if (named == 2) {
      names += ", ...";
      break;
    }
    names += (named++ > 0 ? ", " : "") + plot.series[i].name;
  }
  if (!unit.empty()) return names + " [" + unit + "]";
  return names + (quantity.empty() ? " (unit unknown)" : " (" + quantity + ")");
}

}  // namespace bondsim::ui
