#pragma once

#include <string>
#include <vector>

#include "bondsim/ui/plot_data.h"

namespace bondsim::ui {

/// The y axes of a plot: one per distinct unit, in the order the units first appear.
struct AxisGroups {
  std::vector<std::string> units;       ///< unit of each axis ("" = not known)
  std::vector<std::string> quantities;  ///< with no unit, the quantity of each axis, or ""
  std::vector<int> axisOf;              ///< axis index of each curve, same length as the curves
};

/// Groups the curves by unit: curves of different units never share an axis. Curves of unknown
/// unit are grouped by what is known, their quantity (all flows on one axis, all efforts on
/// another); those of which neither is known share one. An equal-aspect plot (an x-y path)
/// keeps a single axis.
AxisGroups groupByUnit(const PlotData& plot);

/// The title of y axis `axis`: the plot's yLabel when there is one axis of unknown unit; else
/// the first two names of its curves and "[unit]" (or "(flow)", "(unit unknown)").
std::string axisTitle(const PlotData& plot, const AxisGroups& groups, int axis);

}  // namespace bondsim::ui
