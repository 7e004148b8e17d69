#pragma once

#include <QString>

namespace bondsim::ui {

/// A vertical marker on a plot's x axis, e.g. the time of a live parameter change.
struct PlotMarker {
  double x = 0.0;  ///< position on the x axis, in its units (s for a time plot)
  QString label;   ///< drawn at the top of the line, e.g. "U = 5"
};

}  // namespace bondsim::ui
