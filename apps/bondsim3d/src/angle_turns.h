#pragma once

namespace bondsim::viewer {

/// An angle split into whole turns and the rest, both with the angle's sign.
struct AngleTurns {
  int turns = 0;         ///< whole turns of 360 degrees, toward zero
  double degrees = 0.0;  ///< the rest, in (-360, 360), of the same sign as the angle
};

/// Splits `degrees` into whole turns and the rest: 2383.5 -> 6 turns + 223.5, -401 -> -1 turn
/// - 41, 0 and non-finite angles -> 0 turns (and the angle).
AngleTurns splitTurns(double degrees);

/// The angle of `turns` whole turns plus `degrees`, in degrees.
inline double joinTurns(int turns, double degrees) {
  return 360.0 * turns + degrees;
}

}  // namespace bondsim::viewer
