#pragma once

#include <QString>

#include "bondsim/ui/plot_data.h"

namespace bondsim::ui {

/// The curves of `plot` as CSV: "x,<name>..." rows when every curve has the same abscissae,
/// else one "<name>.x,<name>.y" column pair per curve. Numbers are the shortest exact text in
/// the C locale; names with commas or quotes are quoted.
QString plotCsv(const PlotData& plot);

}  // namespace bondsim::ui
