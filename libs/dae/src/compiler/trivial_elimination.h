// trivial-equation elimination: affine equations in at most two unknowns with constant
// coefficients (aliases, sign flips, constant gains, explicit a = g(t)) are solved and substituted
#pragma once

#include <bondsim/expr/substitute.h>

#include <cstddef>
#include <string>
#include <vector>

#include "event_lowering.h"
#include "flat_system.h"

namespace bondsim::dae::compiler {

/// The system IDA sees.
struct ReducedSystem {
  std::vector<std::size_t> unknowns;   ///< indices into the flat unknowns: states first
  std::vector<std::size_t> equations;  ///< indices into the flat equations: differential first
  std::vector<expr::Expr> residuals;   ///< per kept equation, substituted and simplified
  expr::Substitution eliminated;       ///< eliminated unknown -> expression of the kept ones
};

/// Eliminates trivial equations of `system` (or none when `enabled` is false).
ReducedSystem eliminateTrivialEquations(const FlatSystem& system, bool enabled);

/// Moves the start guess of each eliminated algebraic unknown x = a y + b onto the kept unknown
/// y it stands for, y = (x - b) / a, where y has no guess of its own.
void carryStartGuesses(FlatSystem& system, const ReducedSystem& reduced);

/// Gives each algebraic unknown without a guess that `reduced` eliminated the value of its
/// expression at t = 0 from the states' start values and the other guesses (events resolved to
/// their direct values), so that a run without elimination starts where one with it does.
void guessFromElimination(FlatSystem& system, const ReducedSystem& reduced,
                          const std::vector<DiscreteEvent>& events);

}  // namespace bondsim::dae::compiler
