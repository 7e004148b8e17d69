#pragma once

// running compiled test models and checking their Jacobians

#include <bondsim/bondgraph/model.h>
#include <bondsim/dae/compiled_model.h>
#include <bondsim/dae/simulation.h>

#include <string>
#include <vector>

namespace bondsim::dae::test {

/// Every output row of one run.
struct Trace {
  std::vector<double> time;                   ///< s
  std::vector<std::vector<double>> outputs;   ///< per row, outputNames() order
  std::vector<std::vector<double>> channels;  ///< per row, channelNames() order
  SimulationResult result;                    ///< statistics
};

/// Tight default options: rtol 1e-8, atol 1e-10, output every `h` up to `end`.
SolverOptions tightOptions(double end, double h);
/// Compiles and runs `model`.
Trace runModel(const bondgraph::Model& model, const SolverOptions& options,
               const CompileOptions& compile = {});
/// Expects the two traces to have the same rows and outputs within 1e-6 (relative above 1).
void expectSameOutputs(const Trace& a, const Trace& b, const std::string& name);
/// The largest finite-difference mismatch message of the compiled model's Jacobian at its
/// initial point shifted by `shift` (empty when it matches).
std::string jacobianMismatches(const CompiledModel& model, double shift);

}  // namespace bondsim::dae::test
