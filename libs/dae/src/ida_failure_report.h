// the equations to blame when IDA fails at values that leave every residual at zero (an
// accepted step, or consistent initial values): the residual at the iterate IDA last tried
#pragma once

#include <cstddef>
#include <vector>

#include "bondsim/dae/dae_system.h"
#include "bondsim/dae/solver_error.h"

namespace bondsim::dae::detail {

/// The `count` equations with the largest |F| at IDA's last Newton iterate (IDAGetCurrentY
/// and IDAGetCurrentYp of `ida`, `n` unknowns) at time t [s], largest first; empty when IDA
/// has no iterate, the residual throws there, or it is zero there too.
std::vector<Suspect> residualsAtLastIterate(void* ida, const DaeSystem& system, std::size_t n,
                                            double t, std::size_t count);

}  // namespace bondsim::dae::detail
