#pragma once

#include <string>
#include <vector>

namespace bondsim::ui {

/// One curve of a plot: y against x, both of the same length.
struct PlotSeries {
  std::string name;           ///< legend text
  std::vector<double> x;      ///< abscissae, unit of the x axis
  std::vector<double> y;      ///< ordinates, unit of the y axis
  bool markers = false;       ///< a dot at each point and no line (a scatter plot)
  std::string unit = {};      ///< unit of y, e.g. "m"; "" when unknown (one axis per unit)
  std::string quantity = {};  ///< what y is when its unit is not known, e.g. "flow", or ""
  int colour = -1;            ///< palette index (seriesPen); -1 = the curve's position
};

/// What a plot shows: a title, axis labels and curves.
struct PlotData {
  std::string title;               ///< drawn above the plot
  std::string xLabel;              ///< e.g. "time [s]"
  std::string yLabel;              ///< e.g. "voltage [V]"
  std::vector<PlotSeries> series;  ///< drawn in order, each in its own colour
  bool equalAspect = false;        ///< same scale on both axes (for XY paths)
};

}  // namespace bondsim::ui
