// a colour map from a scalar to a colour, with the range and title of its colour bar; no VTK
#pragma once

#include <array>
#include <string>
#include <vector>

namespace bondsim::render {

/// What colours a probe trace: the scalar's title (with its units) and the colour map's range.
struct ColourScale {
  std::string title;  ///< e.g. "Pipe.err (m)", shown above the colour bar
  double min = 0.0;   ///< value drawn in the map's first colour, in the scalar's units
  double max = 0.0;   ///< value drawn in its last colour; min == max: the range of values seen
  /// true when the range follows the values seen
  bool automatic() const { return !(min < max); }
};

/// The bar's title for a channel and its units: "Pipe.err (m)", or "Pipe.err" without units.
std::string colourTitle(const std::string& channel, const std::string& units);

/// The colour (r, g, b in 0-1) at `fraction` of the map, clamped to 0-1: dark blue at 0 through
/// purple and pink to orange at 1 (the first 85 % of matplotlib's "plasma", legible on a light
/// floor).
std::array<double, 3> colourAt(double fraction);

/// Evenly spaced tick values from min to max, `count` >= 2 of them, both ends included.
std::vector<double> tickValues(double min, double max, int count);

/// A tick value as short, locale-independent text: at most 3 significant digits ("0.025",
/// "1.5e-05", "120").
std::string tickText(double value);

}  // namespace bondsim::render
