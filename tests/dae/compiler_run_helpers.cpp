#include "compiler_run_helpers.h"

#include <bondsim/dae/jacobian_check.h>
#include <bondsim/dae/model_dae.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace bondsim::dae::test {

void expectSameOutputs(const Trace& a, const Trace& b, const std::string& name) {
  ASSERT_EQ(a.outputs.size(), b.outputs.size()) << name;
  for (std::size_t i = 0; i < a.outputs.size(); ++i) {
    for (std::size_t j = 0; j < a.outputs[i].size(); ++j) {
      const double scale = std::max(1.0, std::abs(b.outputs[i][j]));
      EXPECT_NEAR(a.outputs[i][j], b.outputs[i][j], 1e-6 * scale)
          << name << " output " << j << " at t = " << a.time[i];
    }
  }
}

SolverOptions tightOptions(double end, double h) {
  SolverOptions o;
  o.endTime = end;
  o.outputInterval = h;
  o.relativeTolerance = 1e-8;
  o.absoluteTolerance = 1e-10;
  return o;
}

Trace runModel(const bondgraph::Model& model, const SolverOptions& options,
               const CompileOptions& compile) {
  const CompiledModel compiled = compileModel(model, compile);
  Trace trace;
  trace.result = simulate(compiled, options, [&](const OutputRow& row) {
    trace.time.push_back(row.time);
    trace.outputs.push_back(row.outputs);
    trace.channels.push_back(row.channels);
    return true;
  });
  return trace;
}

std::string jacobianMismatches(const CompiledModel& model, double shift) {
  ModelDae system(model);
  system.resetDiscreteState();
  std::vector<double> w(system.size()), wdot(system.size());
  system.initialValues(w, wdot);
  for (std::size_t i = 0; i < w.size(); ++i) {
    w[i] += shift * static_cast<double>(i % 7 + 1) / 7.0;
    wdot[i] += 0.5 * shift * static_cast<double>(i % 5 + 1);
  }
  JacobianCheckOptions options;
  options.cj = 3.5;
  return checkJacobian(system, 0.37, w, wdot, options).describe();
}

}  // namespace bondsim::dae::test
