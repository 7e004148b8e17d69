#include "angle_turns.h"

#include <climits>
#include <cmath>

namespace bondsim::viewer {

AngleTurns splitTurns(double degrees) {
  if (!std::isfinite(degrees)) return {0, degrees};
  const double whole = std::trunc(degrees / 360.0);
  if (std::abs(whole) > static_cast<double>(INT_MAX)) return {0, degrees};
  AngleTurns a{static_cast<int>(whole), degrees - 360.0 * whole};
  // rounding can leave the rest a hair past a full turn
  if (a.degrees >= 360.0) a.degrees -= 360.0, ++a.turns;
  if (a.degrees <= -360.0) a.degrees += 360.0, --a.turns;
  return a;
}

}  // namespace bondsim::viewer
