#pragma once

#include <QString>
#include <vector>

#include "bondsim/ui/plot_data.h"

namespace bondsim::ui {

/// The y of curve `s` at abscissa `x`, interpolated linearly between its points (whose x must
/// ascend, as over time); NaN outside its range, for an empty curve or for x not ascending.
double valueAt(const PlotSeries& s, double x);

/// The hover read-out at abscissa `x` (unit of the x axis): "<xLabel> = x", then one line
/// "<name> = <y> <unit>" for each shown curve (`shown[i]`; a missing entry counts as shown)
/// that covers x. Numbers are written with 4 significant digits in the C locale.
QString readoutText(const PlotData& plot, const std::vector<bool>& shown, double x);

}  // namespace bondsim::ui
