// the equations to blame when IDA fails at values that leave every residual at zero (an
// accepted step): the residual of the step IDA tried last, at its iterate and its time
#pragma once

#include <cstddef>
#include <vector>

#include "bondsim/dae/dae_system.h"
#include "bondsim/dae/solver_error.h"

namespace bondsim::dae::detail {

/// What residualsOfTriedStep found.
struct TriedStep {
  double time = 0.0;               ///< tn + h of the step IDA tried last [s]
  std::vector<Suspect> equations;  ///< the largest |F| there, largest first
};

/// The `count` equations with the largest |F| at IDA's last Newton iterate (IDAGetCurrentY
/// and IDAGetCurrentYp of `ida`, `n` unknowns) at the time of the step it tried last (tn + h,
/// IDAGetCurrentTime + IDAGetCurrentStep); no equations when IDA has no iterate, the residual
/// throws there, or it is zero there too.
TriedStep residualsOfTriedStep(void* ida, const DaeSystem& system, std::size_t n,
                               std::size_t count);

}  // namespace bondsim::dae::detail
