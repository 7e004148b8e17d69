#pragma once

#include <functional>
#include <vector>

#include "bondsim/dae/compiled_model.h"
#include "bondsim/dae/solver_options.h"
#include "bondsim/dae/solver_statistics.h"

namespace bondsim::dae {

/// One output row: the time, the display / ipc channels and the named outputs.
struct OutputRow {
  double time = 0.0;             ///< s
  std::vector<double> channels;  ///< CompiledModel::channelNames() order
  std::vector<double> outputs;   ///< CompiledModel::outputNames() order
  std::vector<double> energy;    ///< ModelInfo::energy order [W or J]; empty without the option
};

/// What simulate() reports.
struct SimulationResult {
  RunResult run;    ///< solver statistics, final time, early stop
  long rows = 0;    ///< rows handed to the callback
  long events = 0;  ///< discontinuity events handled
};

/// Runs `model` with IDA on the output grid of `options`; calls onRow at every output time
/// (returning false stops the run). Throws SolverError on solver failure.
SimulationResult simulate(const CompiledModel& model, const SolverOptions& options,
                          const std::function<bool(const OutputRow&)>& onRow);

class ModelDae;

/// Like simulate(), but the row callback also receives the run's ModelDae, e.g. to set the ipc
/// outputs (ModelDae::setExternalInput) from a viewer's replies between rows.
SimulationResult simulateWithSystem(const CompiledModel& model, const SolverOptions& options,
                                    const std::function<bool(const OutputRow&, ModelDae&)>& onRow);

/// Solver options from a model's stored run settings (end time, output interval, max step,
/// tolerances).
SolverOptions solverOptionsFor(const bondgraph::Model& model);

}  // namespace bondsim::dae
