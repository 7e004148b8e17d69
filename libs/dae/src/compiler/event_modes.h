// the modes of a model's events: chosen from values with the right-limit rule, and settled by
// event iteration until no mode changes
#pragma once

#include <cstddef>
#include <span>
#include <vector>

#include "compiled_data.h"

namespace bondsim::dae::compiler {

/// The value a switch event's mode takes for switching function g (sign: g = a; relations:
/// g = a - b): sign gives -1 / 0 / +1, a relation 0 / 1, with the mathematical value at g = 0.
double switchMode(EventKind kind, double g);

/// Values of the switching functions and their time rates at one instant.
struct SwitchSample {
  std::vector<double> a;     ///< first argument per event
  std::vector<double> b;     ///< second argument per event
  std::vector<double> aDot;  ///< d a / dt along (w, w') per event [1/s]
  std::vector<double> bDot;  ///< d b / dt per event [1/s]
};

/// How close to zero a switching function counts as sitting on its boundary, for arguments of
/// size |a|, |b|: 1e-12 of their scale (at least 1e-12).
double boundaryTolerance(double a, double b);

/// How far from zero a switching function whose root IDA just reported may sit once the
/// algebraic unknowns are made consistent (the root is found on interpolated values): 1e-6 of
/// the arguments' scale.
double rootReach(double a, double b);

/// The band h put around g = 0 while g sticks there (its roots are g - h and g + h).
double stickingBand(double a, double b);

/// The right-limit mode of event `ev` from a sample: the mathematical mode of g off the
/// boundary; on it, the mode of the side that g moves to (g' by the sample's rates), or the
/// mode at g = 0 when g does not move. The boundary is |g| <= max(band, boundaryTolerance);
/// `sticks` tells whether g stays on it.
double rightLimitMode(const CompiledEvent& ev, double a, double b, double aDot, double bDot,
                      double band, bool& sticks);

/// The right-limit sector of a mod or floor event (k of mod's a - b k, or floor(a)).
double rightLimitSector(const CompiledEvent& ev, double a, double b, double aDot, double bDot);

}  // namespace bondsim::dae::compiler
