#pragma once

#include <string>
#include <vector>

namespace bondsim::dae {

/// Counters of one run, summed over all IDAReInit segments.
struct SolverStatistics {
  long steps = 0;                         ///< internal time steps
  long residualEvaluations = 0;           ///< residual calls by IDA (including IDACalcIC)
  long jacobianResidualEvaluations = 0;   ///< residual calls for difference-quotient Jacobians
  long jacobianEvaluations = 0;           ///< Jacobian evaluations (analytic or DQ)
  long nonlinearIterations = 0;           ///< Newton iterations
  long errorTestFailures = 0;             ///< local error test failures
  long nonlinearConvergenceFailures = 0;  ///< Newton convergence failures
  long rootFunctionEvaluations = 0;       ///< g evaluations
  long rootEvents = 0;                    ///< roots handed to DaeSystem::onRoot
  long reinitialisations = 0;             ///< IDAReInit calls after discrete changes
  long quadratureEvaluations = 0;         ///< quadrature rate evaluations (adaptive Simpson)
  double wallTimeSeconds = 0.0;           ///< wall time of the whole run [s]
};

/// Outcome of IdaSolver::run.
struct RunResult {
  SolverStatistics statistics;        ///< counters and wall time
  double finalTime = 0.0;             ///< time of the last output [s]
  bool stoppedEarly = false;          ///< the output callback or onRoot asked to stop
  std::vector<std::string> warnings;  ///< IDA's warning messages (the first 20)
};

}  // namespace bondsim::dae
