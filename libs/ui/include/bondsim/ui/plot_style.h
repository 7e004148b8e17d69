#pragma once

#include <QColor>
#include <QPen>
#include <QString>
#include <cstddef>

namespace bondsim::ui {

/// The number of colours in the plots' qualitative palette (Tableau 10).
inline constexpr std::size_t kPaletteSize = 10;

/// The colour of curve `index` (0-based): the palette's colours in turn.
QColor seriesColour(std::size_t index);
/// The line style of curve `index`: solid for the first kPaletteSize curves, then dashed,
/// dotted and dash-dotted, so that no two of the first 40 curves look the same.
Qt::PenStyle seriesStyle(std::size_t index);
/// The pen of curve `index`, `width` px wide.
QPen seriesPen(std::size_t index, double width);
/// The tick step for about `target` intervals over [lo, hi]: 1, 2 or 5 x 10^k (0 when the
/// span is empty or not finite).
double niceStep(double lo, double hi, int target);
/// The printf format of tick labels `step` apart (e.g. "%.2f"; "%.3g" past 1e5 or below 1e-3).
QString tickFormat(double step, double magnitude);
/// The label of tick `value` on an axis with ticks `step` apart and values up to `magnitude`, in
/// tickFormat's form with a short exponent ("5e-7", "-1.5e-6", "2e5"; 0 as "0").
QString tickLabel(double value, double step, double magnitude);

}  // namespace bondsim::ui
