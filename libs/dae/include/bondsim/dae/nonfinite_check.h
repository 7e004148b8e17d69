#pragma once

// the stop on a NaN or an infinity in a run's states or output rows

#include <optional>
#include <span>
#include <string>

#include "bondsim/dae/compiled_model.h"
#include "bondsim/dae/simulation.h"
#include "bondsim/dae/solver_error.h"

namespace bondsim::dae {

/// A run stopped because a state or a row value is NaN or infinite (SolverOptions::
/// allowNonfinite off); time() is the row's time [s].
class NonfiniteValueError : public SolverError {
 public:
  using SolverError::SolverError;
};

/// The first non-finite value among the unknowns `w` (length model.size(), may be empty), the
/// row's channels and its outputs, described as e.g. "state 'Mass.p' of component 'Mass' is
/// nan at t = 0.25 s"; nullopt when all are finite.
std::optional<std::string> describeNonfinite(const CompiledModel& model, const OutputRow& row,
                                             std::span<const double> w);

/// Throws NonfiniteValueError with describeNonfinite's text, if there is one.
void stopOnNonfinite(const CompiledModel& model, const OutputRow& row, std::span<const double> w);

}  // namespace bondsim::dae
