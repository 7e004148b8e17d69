#include "bondsim/dae/simulation.h"

#include "bondsim/dae/ida_solver.h"
#include "bondsim/dae/model_dae.h"
#include "bondsim/dae/nonfinite_check.h"

#include <chrono>
#include <cmath>

namespace bondsim::dae {

namespace {

// a model with no unknowns left: every output is explicit in t, evaluated on the grid
SimulationResult evaluateOnly(const CompiledModel& model, ModelDae& system,
                              const SolverOptions& options, OutputRow& row,
                              const std::function<bool(const OutputRow&, ModelDae&)>& onRow) {
  options.validate();
  const auto started = std::chrono::steady_clock::now();
  SimulationResult result;
  const double h = options.outputInterval;
  for (long long k = 0;; ++k) {
    double t = options.startTime + static_cast<double>(k) * h;
    const bool last = t >= options.endTime - 1e-9 * h;
    if (last) t = options.endTime;
    system.setStartTime(t);
    system.initialValues({}, {});
    system.channels(t, {}, {}, row.channels);
    system.outputs(t, {}, {}, row.outputs);
    system.energy(t, {}, {}, row.energy);
    row.time = t;
    if (!options.allowNonfinite) stopOnNonfinite(model, row, {});
    ++result.rows;
    result.run.finalTime = t;
    if (onRow && !onRow(row, system)) {
      result.run.stoppedEarly = !last;
      break;
    }
    if (last) break;
  }
  result.run.statistics.wallTimeSeconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  return result;
}

}  // namespace

SimulationResult simulate(const CompiledModel& model, const SolverOptions& options,
                          const std::function<bool(const OutputRow&)>& onRow) {
  return simulateWithSystem(model, options, [&onRow](const OutputRow& row, ModelDae&) {
    return onRow ? onRow(row) : true;
  });
}

SimulationResult simulateWithSystem(const CompiledModel& model, const SolverOptions& options,
                                    const std::function<bool(const OutputRow&, ModelDae&)>& onRow) {
  ModelDae system(model);
  system.setStartTime(options.startTime);
  SimulationResult result;
  OutputRow row;
  row.channels.resize(model.channelNames().size());
  row.outputs.resize(model.outputNames().size());
  row.energy.resize(model.info().energy.size());
  if (model.size() == 0) return evaluateOnly(model, system, options, row, onRow);
  IdaSolver solver(system, options);
  result.run = solver.run([&](double t, std::span<const double> w, std::span<const double> wdot) {
    row.time = t;
    system.channels(t, w, wdot, row.channels);
    system.outputs(t, w, wdot, row.outputs);
    system.energy(t, w, wdot, row.energy);
    if (!options.allowNonfinite) stopOnNonfinite(model, row, w);
    ++result.rows;
    return onRow ? onRow(row, system) : true;
  });
  result.events = system.eventCount();
  return result;
}

SolverOptions solverOptionsFor(const bondgraph::Model& model) {
  SolverOptions options;
  options.endTime = model.run.endTime;
  options.outputInterval = model.run.outputInterval;
  options.maxStep = model.run.maxStep;
  options.relativeTolerance = model.run.relTol;
  options.absoluteTolerance = model.run.absTol;
  options.suppressAlgebraicErrorTest = model.run.suppressAlgebraicErrorTest;
  return options;
}

}  // namespace bondsim::dae
