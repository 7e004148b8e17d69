#pragma once

#include <utility>
#include <vector>

#include "bondsim/ui/plot_data.h"

namespace bondsim::ui {

/// The ranges the axes of a plot show, in the units of each axis.
struct PlotRanges {
  std::pair<double, double> x;               ///< [min, max] of the x axis
  std::vector<std::pair<double, double>> y;  ///< [min, max] of each y axis
};

/// The ranges that show the shown curves (`shown[i]`; a missing entry counts as shown): x over
/// all of them, each y axis over its own curves (`axisOf[i]` into `axes` axes) with 5 % room,
/// out to whole ticks. An equal-aspect plot (axes = 1) gets the same units per pixel on both
/// axes over a plot area of `width` x `height` px, centred on the data with 4 % room. Empty or
/// flat data gets a unit range; non-finite points are left out.
PlotRanges plotRanges(const PlotData& plot, const std::vector<bool>& shown,
                      const std::vector<int>& axisOf, std::size_t axes, double width,
                      double height);

}  // namespace bondsim::ui
